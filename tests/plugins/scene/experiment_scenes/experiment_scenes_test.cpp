// experiment_scenes: the pick-and-place scenes give the robot a box that all its targets fit into at once.
#include "experiment_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fewgrasp/pipeline/yaml_config.h"
#include "fewgrasp/world/families.h"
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

// Checks every target of every episode against the box's floor (its inside): each fits on its
// own, and all of them (copies counted) fit side by side, 15 mm apart, by area, in as many
// layers as the walls are high for the tallest target.
void expectTargetsFitTheBox(bool ordered, int copies) {
  YamlConfig cfg = YamlConfig::parse(std::string("{scenario: pick_place, episodes: 60, support: 1, ordered: ") +
                                         (ordered ? "true" : "false") + ", copies: " + std::to_string(copies) + "}",
                                     "test.yaml");
  ExperimentScenes scenes(cfg.readParams(ExperimentScenes::schema(), cfg.root(), "params"));
  cfg.throwIfProblems();
  int checked = 0, largest = 0;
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
    double footprint_area = 0, tallest = 0;
    int targets = 0;
    for (const auto& o : objects) {
      if (o.model->id.rfind("d", 0) == 0 || o.model->id == "box_o2") continue;  // distractors, the box
      const Eigen::Vector2d size = extents(o.model->parts);
      EXPECT_LE(size.minCoeff() + 0.01, inside.minCoeff() + 1e-12) << o.model->id << " in episode " << e;
      EXPECT_LE(size.maxCoeff() + 0.01, inside.maxCoeff() + 1e-12) << o.model->id << " in episode " << e;
      footprint_area += (size.x() + 0.015) * (size.y() + 0.015);
      tallest = std::max(tallest, o.model->height());
      ++targets;
      ++checked;
    }
    EXPECT_EQ(targets, ordered ? 5 : copies) << "episode " << e;
    const double layers = std::max(1.0, std::floor(box->model->height() / tallest));
    if (ordered && footprint_area > layers * inside.prod()) {
      // Five targets need more than the largest box: the scene gets exactly that box.
      EXPECT_NEAR(inside.x(), world::kMaxContainerInnerLength, 1e-9) << "episode " << e;
      EXPECT_NEAR(inside.y(), world::kMaxContainerInnerWidth, 1e-9) << "episode " << e;
      ++largest;
    } else {
      EXPECT_LE(footprint_area, layers * inside.prod() + 1e-12) << "episode " << e << ": " << targets << " targets";
    }
  }
  EXPECT_GE(checked, 20);
  if (!ordered) EXPECT_EQ(largest, 0);
}

TEST(ExperimentScenes, AllThreeCopiesOfAPickAndPlaceTargetFitInsideTheirBoxAtOnce) { expectTargetsFitTheBox(false, 3); }

TEST(ExperimentScenes, EveryTargetOfAnOrderedSequenceFitsInsideTheOneBoxAtOnce) { expectTargetsFitTheBox(true, 1); }

}  // namespace
}  // namespace fewgrasp::experiment_scenes
