#include "fewgrasp/evaluation/compare_single_object.h"

#include "fewgrasp/core/error.h"
#include "fewgrasp/core/random.h"
#include "fewgrasp/execution/good_grasps.h"
#include "fewgrasp/world/arrangement.h"
#include "fewgrasp/world/labels.h"
#include "fewgrasp/world/renderer.h"
#include "fewgrasp/world/task_plan.h"
#include "fewgrasp/world/world_config.h"

namespace fewgrasp::evaluation {

std::vector<SingleObjectScene> makeSingleObjectScenes(const std::filesystem::path& dataset_dir, int count,
                                                      std::uint64_t seed, const std::string& pool_name) {
  const auto file = dataset_dir / "generation.yaml";
  if (!std::filesystem::exists(file))
    throw InputError(file.string() + ": not found; single-object scenes are rendered from the world config that "
                     "generated the dataset (fewgrasp dataset generate writes it)");
  if (pool_name != "train" && pool_name != "test")
    throw InputError("single-object pool '" + pool_name + "': expected train or test");
  const world::WorldConfig config = world::WorldConfig::load(file);
  // The same catalogue as the dataset: WorldPlan builds it from the config's seed.
  const world::WorldPlan plan = world::WorldPlan::make(config);
  const std::vector<std::size_t> pool =
      plan.catalogue->pool(pool_name == "train" ? world::Pool::Train : world::Pool::Test);
  if (pool.empty()) throw InputError(file.string() + ": the " + pool_name + " pool has no objects");
  const world::Renderer renderer(config.camera);
  execution::GoodGraspCache good;
  Rng rng(seed);
  const std::vector<std::size_t> order = rng.fork(1).permutation(pool.size());
  std::vector<SingleObjectScene> out;
  for (int i = 0; i < count; ++i) {
    const world::CatalogueEntry& entry = plan.catalogue->at(pool[order[std::size_t(i) % order.size()]]);
    Rng scene_rng = rng.fork(100 + std::uint64_t(i));
    world::ArrangementRequest req;
    req.targets = {entry.model};
    req.target_points = {0};
    req.clutter = world::Clutter::NonCluttered;
    req.distractors = 0;
    const world::Arrangement a = world::arrange(req, config.arrangement, config.camera, scene_rng);
    if (a.status != world::ArrangementStatus::Placed) continue;
    SingleObjectScene s;
    s.object_id = entry.model->id;
    s.family = entry.model->family;
    const world::RenderResult render = renderer.render(a.scene);
    s.image = render.image;
    for (const world::ImageGrasp& g : world::objectGrasps(a.scene, 0, config.camera)) s.grasps.push_back(g.grasp);
    for (const world::ImageGrasp& g :
         world::shownGrasps(a.scene, 0, good.of(*entry.model), config.camera, render.instances, render.image.depth))
      s.grasps.push_back(g.grasp);
    if (!s.grasps.empty()) out.push_back(std::move(s));
  }
  return out;
}

}  // namespace fewgrasp::evaluation
