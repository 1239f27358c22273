// The synthetic environment: observation, support set, truth, and a scene that can change.
#include <gtest/gtest.h>

#include "fewgrasp/world/synthetic_environment.h"

using namespace fewgrasp;
using namespace fewgrasp::world;

namespace {

std::unique_ptr<SyntheticEnvironment> makeEnvironment() {
  static const WorldConfig c = WorldConfig::load(std::string(FEWGRASP_SOURCE_DIR) + "/examples/datasets/tiny.yaml");
  static const WorldPlan p = WorldPlan::make(c);
  auto renderer = std::make_shared<const Renderer>(c.camera);
  const TaskPlan& t = *p.tasksOf("test1")[1];
  RenderedTask rt = renderTask(p, t, *renderer, 3);
  std::vector<RenderedExample> support(rt.examples.begin(), rt.examples.begin() + 2);
  Scene query = rt.examples[2].scene;
  return std::make_unique<SyntheticEnvironment>(
      "test1/" + t.id, renderer, support, query,
      std::array<std::string, 2>{p.catalogue->at(t.targets[0]).model->id, p.catalogue->at(t.targets[1]).model->id},
      t.points, NoiseOptions{}, 5);
}

}  // namespace

TEST(SyntheticEnvironment, SupportSetHasBothBranchesWithMasksUnderTheGrasp) {
  auto env = makeEnvironment();
  const SupportSet s = env->support(5);
  ASSERT_EQ(s.examples.size(), 2u) << "only 2 support examples exist";
  EXPECT_NO_THROW(s.validate());
  EXPECT_EQ(s.branches(), 2);
  for (const auto& ex : s.examples)
    for (const auto& t : ex.targets) {
      ASSERT_TRUE(t.has_value());
      EXPECT_GT(t->mask.at<std::uint8_t>(int(std::lround(t->grasp.y)), int(std::lround(t->grasp.x))), 0);
    }
}

TEST(SyntheticEnvironment, RemovingALiftedTargetUpdatesTruthAndObservation) {
  auto env = makeEnvironment();
  Environment& base = *env;
  auto* world = dynamic_cast<SyntheticEnvironment*>(&base);
  ASSERT_NE(world, nullptr) << "executors reach the scene through dynamic_cast";
  auto truth = base.truth();
  ASSERT_EQ(truth.size(), 2u);
  const RgbdImage before = base.observe();
  const auto g = truth[0].grasps.at(0);
  const int idx = world->targetIndex(0);
  ASSERT_GE(idx, 0);
  world->scene().remove(std::size_t(idx));
  EXPECT_EQ(world->targetIndex(0), -1);
  truth = base.truth();
  ASSERT_EQ(truth.size(), 1u);
  EXPECT_EQ(truth[0].branch, 1);
  const RgbdImage after = base.observe();
  // Where o1 was grasped the camera now sees something lower (the table or what lay below).
  EXPECT_GT(after.depthAt(g.x, g.y), before.depthAt(g.x, g.y) + 0.005);
}

TEST(SyntheticEnvironment, MovingAnObjectMovesItsTruth) {
  auto env = makeEnvironment();
  const auto before = env->truth();
  const int idx = env->targetIndex(1);
  env->scene().objects[std::size_t(idx)].pose.x += 0.02;  // 2 cm away from the robot
  const auto after = env->truth();
  ASSERT_EQ(after.size(), 2u);
  // Robot +x is image up (-v): about 23 px at table height.
  EXPECT_NEAR(after[1].grasps[0].y - before[1].grasps[0].y, -0.02 * 680 / 0.58, 3.0);
  EXPECT_NEAR(after[1].grasps[0].x, before[1].grasps[0].x, 0.5);
}
