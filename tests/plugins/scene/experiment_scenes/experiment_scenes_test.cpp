// experiment_scenes: the pick-and-place scenes give the robot a box its targets fit into.
#include "experiment_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "fewgrasp/pipeline/yaml_config.h"
#include "fewgrasp/world/synthetic_environment.h"

namespace fewgrasp::experiment_scenes {
namespace {

// Extents of a set of outlines along the object's own x and y.
Eigen::Vector2d extents(const std::vector<world::Part>& parts) {
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const auto& p : parts)
    for (const auto& v : p.outline) { lo = lo.cwiseMin(v); hi = hi.cwiseMax(v); }
  return hi - lo;
}

// Checks every target of every episode against the box's floor (its inside).
void expectTargetsFitTheBox(bool ordered) {
  YamlConfig cfg = YamlConfig::parse(
      std::string("{scenario: pick_place, episodes: 20, support: 1, ordered: ") + (ordered ? "true" : "false") + "}",
      "test.yaml");
  ExperimentScenes scenes(cfg.readParams(ExperimentScenes::schema(), cfg.root(), "params"));
  cfg.throwIfProblems();
  int checked = 0;
  for (std::size_t e = 0; e < scenes.episodeCount(); ++e) {
    auto env = scenes.open(e, 1);
    auto& w = dynamic_cast<world::SyntheticEnvironment&>(*env);
    const auto& objects = w.scene().objects;
    const auto box = std::find_if(objects.begin(), objects.end(), [](const auto& o) { return o.model->id == "box_o2"; });
    ASSERT_NE(box, objects.end());
    std::vector<world::Part> floor;
    for (const auto& part : box->model->parts)
      if (part.name == "floor") floor.push_back(part);
    ASSERT_EQ(floor.size(), 1u);
    const Eigen::Vector2d inside = extents(floor);
    for (const auto& o : objects) {
      if (o.model->id.rfind("d", 0) == 0 || o.model->id == "box_o2") continue;  // distractors, the box
      const Eigen::Vector2d size = extents(o.model->parts);
      EXPECT_LE(size.minCoeff() + 0.01, inside.minCoeff() + 1e-12) << o.model->id << " in episode " << e;
      EXPECT_LE(size.maxCoeff() + 0.01, inside.maxCoeff() + 1e-12) << o.model->id << " in episode " << e;
      ++checked;
    }
  }
  EXPECT_GE(checked, 20);
}

TEST(ExperimentScenes, EveryPickAndPlaceTargetFitsInsideItsBox) { expectTargetsFitTheBox(false); }

TEST(ExperimentScenes, EveryTargetOfAnOrderedSequenceFitsInsideTheOneBox) { expectTargetsFitTheBox(true); }

}  // namespace
}  // namespace fewgrasp::experiment_scenes
