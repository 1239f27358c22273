#include "fewgrasp/world/synthetic_environment.h"

#include <algorithm>

#include "fewgrasp/core/error.h"

namespace fewgrasp::world {

SyntheticEnvironment::SyntheticEnvironment(std::string id, std::shared_ptr<const Renderer> renderer,
                                           std::vector<RenderedExample> support, Scene scene,
                                           std::array<std::string, 2> target_ids, std::array<int, 2> target_points,
                                           NoiseOptions noise, std::uint64_t noise_seed)
    : SyntheticEnvironment(std::move(id), std::move(renderer),
                           std::vector<SceneTask>{SceneTask{std::move(support), std::move(target_ids), target_points}},
                           std::move(scene), noise, noise_seed) {}

SyntheticEnvironment::SyntheticEnvironment(std::string id, std::shared_ptr<const Renderer> renderer,
                                           std::vector<SceneTask> tasks, Scene scene, NoiseOptions noise,
                                           std::uint64_t noise_seed)
    : id_(std::move(id)), renderer_(std::move(renderer)), tasks_(std::move(tasks)), scene_(std::move(scene)),
      noise_(noise), noise_rng_(noise_seed) {
  if (!renderer_) throw UsageError("SyntheticEnvironment: null renderer");
  if (tasks_.empty()) throw UsageError("SyntheticEnvironment " + id_ + ": no task");
}

void SyntheticEnvironment::selectInSequence(int i) {
  checkSequenceIndex(i);
  current_ = std::size_t(i);
}

RgbdImage SyntheticEnvironment::observe() {
  return noise_.enabled() ? renderer_->render(scene_, noise_, noise_rng_).image : renderer_->render(scene_).image;
}

SupportSet SyntheticEnvironment::support(int shots) {
  SupportSet s;
  s.task_id = id_;
  const auto& examples = task().support;
  const int n = std::min<int>(std::max(shots, 0), int(examples.size()));
  for (int i = 0; i < n; ++i) {
    const RenderedExample& ex = examples[std::size_t(i)];
    SupportExample se;
    se.image = ex.render.image;
    se.targets.resize(2);
    for (const auto& o : ex.objects) {
      if (o.branch < 0 || o.target_grasps.empty()) continue;
      DemonstratedGrasp d;
      d.grasp = o.target_grasps.front().grasp;
      d.second_point_px = o.target_grasps.front().second_point_px;
      d.mask = ex.render.instances == int(o.scene_index + 1);
      se.targets[std::size_t(o.branch)] = d;
    }
    s.examples.push_back(std::move(se));
  }
  return s;
}

int SyntheticEnvironment::targetIndex(int branch) const {
  if (branch < 0 || branch > 1) throw UsageError("targetIndex: branch " + std::to_string(branch) + "; expected 0 or 1");
  return scene_.find(task().target_ids[std::size_t(branch)]);
}

std::vector<ObjectTruth> SyntheticEnvironment::objectTruth() const {
  const RenderResult r = renderer_->render(scene_);
  return labelScene(scene_, r, renderer_->camera(), task().target_ids, task().target_points);
}

std::vector<TargetTruth> SyntheticEnvironment::truth() const {
  const RenderResult r = renderer_->render(scene_);
  // labelScene's target grasps: the task point's grasps, with the turned copies of a
  // symmetric point only where the picture shows them.
  const std::vector<ObjectTruth> objects = labelScene(scene_, r, renderer_->camera(), task().target_ids, task().target_points);
  std::vector<TargetTruth> out;
  for (int b = 0; b < 2; ++b) {
    const int idx = targetIndex(b);
    if (idx < 0) continue;
    TargetTruth t;
    t.branch = b;
    t.object_id = task().target_ids[std::size_t(b)];
    for (const auto& g : objects[std::size_t(idx)].target_grasps) t.grasps.push_back(g.grasp);
    t.mask = r.instances == idx + 1;
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace fewgrasp::world
