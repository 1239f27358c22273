// Labels of symmetric objects: every turn of a symmetric point is a label, the designated
// turn first, and a turned copy the picture does not show is dropped.
#include <gtest/gtest.h>

#include <map>

#include <cmath>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/error.h"
#include "fewgrasp/world/arrangement.h"
#include "fewgrasp/world/families.h"
#include "fewgrasp/world/labels.h"
#include "fewgrasp/world/renderer.h"
#include "fewgrasp/world/task_plan.h"
#include "fewgrasp/world/world_config.h"

using namespace fewgrasp;
using namespace fewgrasp::world;

namespace {

const WorldConfig& config() {
  static const WorldConfig c = WorldConfig::load(std::string(FEWGRASP_SOURCE_DIR) + "/examples/datasets/tiny.yaml");
  return c;
}

// One object of `family_name`, alone on the table where the camera sees it.
Scene lone(const std::string& family_name, std::uint64_t seed) {
  Rng rng(seed);
  ArrangementRequest req;
  req.targets = {std::make_shared<const ObjectModel>(family(family_name).build(family_name + "_x", rng))};
  req.target_points = {0};
  req.distractors = 0;
  const Arrangement a = arrange(req, config().arrangement, config().camera, rng);
  EXPECT_EQ(a.status, ArrangementStatus::Placed);
  return a.scene;
}

// Grasp-angle difference folded into [0, 90] degrees (angles are modulo 180).
double angleGap(double a, double b) {
  const double d = std::fmod(std::fabs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}

}  // namespace

// The families that look the same turned, with their order; every other family has none.
const std::map<std::string, int>& symmetricFamilies() {
  static const std::map<std::string, int> orders = {{"box", 2},   {"hole_block", 4}, {"dumbbell", 2}, {"cross", 4},
                                                    {"ring", 8},  {"star", 5},       {"tripod", 3}};
  return orders;
}

TEST(Families, OnlyTheSymmetricFamiliesDeclareTurns) {
  for (const auto& f : families()) {
    Rng rng(5);
    const ObjectModel m = f.build(f.name + "_x", rng);
    const auto it = symmetricFamilies().find(f.name);
    const int expected = it == symmetricFamilies().end() ? 1 : it->second;
    for (const auto& dp : m.points) EXPECT_EQ(dp.symmetry_order, expected) << f.name;
  }
}

TEST(Families, ASymmetricObjectCoversTheSamePlacesWhenTurned) {
  // The symmetry is real: a point lies on the object exactly when it does turned by 360/n.
  for (const auto& [name, order] : symmetricFamilies())
    for (std::uint64_t seed = 0; seed < 6; ++seed) {
      Rng rng(seed);
      const ObjectModel m = family(name).build(name + "_x", rng);
      const int n = m.points[0].symmetry_order;
      const Eigen::Rotation2Dd R(2 * M_PI / n);
      int mismatches = 0, on = 0;
      for (double x = -0.09; x <= 0.09; x += 0.0013)
        for (double y = -0.09; y <= 0.09; y += 0.0013) {
          const Eigen::Vector2d p(x, y);
          double top = -1, turned = -1;
          for (const auto& part : m.parts) {
            if (auto t = part.topAt(p)) top = std::max(top, *t);
            if (auto t = part.topAt(R * p)) turned = std::max(turned, *t);
          }
          on += top >= 0;
          mismatches += std::fabs(top - turned) > 1e-6;
        }
      EXPECT_GT(on, 500) << name;
      EXPECT_LE(mismatches, on / 200) << name << " seed " << seed << ": not the same turned";
    }
}

TEST(ObjectModel, ValidateRejectsASymmetryOrderThatTurnsThePointOffTheObject) {
  Rng rng(1);
  ObjectModel m = family("hammer").build("hammer_x", rng);
  m.points[0].symmetry_order = 4;  // the handle point turned a quarter round lands beside the handle
  EXPECT_THROW(m.validate(), UsageError);
  m.points[0].symmetry_order = 0;
  EXPECT_THROW(m.validate(), UsageError);
}

TEST(PointGrasps, EveryTurnOfASymmetricPointIsLabelledTheDesignatedOneFirst) {
  const Scene scene = lone("hole_block", 3);
  const auto grasps = pointGrasps(scene, 0, 0, config().camera);
  ASSERT_EQ(grasps.size(), 4u);
  const Eigen::Vector2d centre = config().camera.robotToPixel(scene.objects[0].pose.toRobot({0, 0}, 0.03));
  const double r0 = std::hypot(grasps[0].grasp.x - centre.x(), grasps[0].grasp.y - centre.y());
  for (int k = 0; k < 4; ++k) {
    const auto& g = grasps[std::size_t(k)];
    EXPECT_EQ(g.turn, k);
    EXPECT_NEAR(g.grasp.width_px, grasps[0].grasp.width_px, 2.0);
    // A quarter turn turns the closing direction by 90 degrees, and the centre about the block's.
    EXPECT_NEAR(angleGap(g.grasp.angle_deg, grasps[0].grasp.angle_deg + 90.0 * k), 0.0, 2.0) << k;
    EXPECT_NEAR(std::hypot(g.grasp.x - centre.x(), g.grasp.y - centre.y()), r0, 2.0) << k;
    if (k > 0) {
      EXPECT_GT(std::hypot(g.grasp.x - grasps[0].grasp.x, g.grasp.y - grasps[0].grasp.y), r0) << k;
    }
  }
  // An object without symmetry keeps one grasp per oriented point.
  EXPECT_EQ(pointGrasps(lone("hammer", 3), 0, 0, config().camera).size(), 1u);
}

TEST(LabelScene, DropsATurnedCopyThePictureDoesNotShowButKeepsTheDesignatedTurn) {
  const Scene scene = lone("box", 4);
  const Renderer renderer(config().camera);
  RenderResult r = renderer.render(scene);
  const std::array<std::string, 2> ids{scene.objects[0].model->id, "none"};
  auto labels = labelScene(scene, r, config().camera, ids, {0, 0});
  ASSERT_EQ(labels.size(), 1u);
  ASSERT_EQ(labels[0].target_grasps.size(), 2u) << "both walls of an unoccluded box";
  EXPECT_EQ(labels[0].grasps.size(), 2u);
  // Something covers the near wall (turn 1) in the picture: it is no longer a label; the
  // demonstrated far wall stays.
  const PlanarGrasp hidden = labels[0].target_grasps[1].grasp;
  cv::circle(r.instances, cv::Point(int(std::lround(hidden.x)), int(std::lround(hidden.y))), 6, cv::Scalar(7), cv::FILLED);
  labels = labelScene(scene, r, config().camera, ids, {0, 0});
  ASSERT_EQ(labels[0].target_grasps.size(), 1u);
  EXPECT_EQ(labels[0].target_grasps[0].turn, 0);
  ASSERT_EQ(labels[0].grasps.size(), 1u);
  EXPECT_EQ(labels[0].grasps[0].turn, 0);
}

TEST(ImageGrasp, TheDesignatedPointSeenThroughItIsThePointsLabel) {
  // pointGrasps is imageGrasp of the designated point: the same pixel, angle and width.
  const Scene scene = lone("hammer", 3);
  const DesignatedPoint& dp = scene.objects[0].model->points[0];
  const Part& part = scene.objects[0].model->parts[std::size_t(scene.objects[0].model->partIndex(dp.part))];
  const ImageGrasp a = pointGrasps(scene, 0, 0, config().camera).front();
  const ImageGrasp b = imageGrasp(scene, 0, {dp.position, *part.topAt(dp.position), dp.closing_angle_rad, dp.width_m, dp.part},
                                  config().camera);
  EXPECT_NEAR(a.grasp.x, b.grasp.x, 1e-9);
  EXPECT_NEAR(a.grasp.y, b.grasp.y, 1e-9);
  EXPECT_NEAR(a.grasp.angle_deg, b.grasp.angle_deg, 1e-9);
  EXPECT_NEAR(a.grasp.width_px, b.grasp.width_px, 1e-9);
  EXPECT_EQ(b.point, -1) << "not a designated point";
  EXPECT_THROW(imageGrasp(scene, 1, {}, config().camera), UsageError);
}

TEST(ShownGrasps, KeepsOnlyGraspsWhoseCentreThePictureShowsOnTheObject) {
  const Scene scene = lone("box", 4);
  const Renderer renderer(config().camera);
  RenderResult r = renderer.render(scene);
  // One grasp on the far wall's middle (designated) and one off the object, on the table.
  const DesignatedPoint& dp = scene.objects[0].model->points[0];
  const ObjectGrasp on{dp.position, 0.0, dp.closing_angle_rad, dp.width_m, dp.part};
  ObjectGrasp on_top = on;
  for (const Part& p : scene.objects[0].model->parts)
    if (auto t = p.topAt(dp.position)) on_top.top_m = std::max(on_top.top_m, *t);
  const ObjectGrasp off{{0.3, 0.3}, 0.0, 0.0, 0.03, "none"};
  EXPECT_EQ(shownGrasps(scene, 0, {on_top, off}, config().camera, r.instances, r.image.depth).size(), 1u);
  // At the wrong height (the table under the wall) the depth image does not show it.
  EXPECT_TRUE(shownGrasps(scene, 0, {on}, config().camera, r.instances, r.image.depth).empty());
  // Covered by something else in the picture: gone.
  const ImageGrasp px = imageGrasp(scene, 0, on_top, config().camera);
  cv::circle(r.instances, cv::Point(int(std::lround(px.grasp.x)), int(std::lround(px.grasp.y))), 4, cv::Scalar(9), cv::FILLED);
  EXPECT_TRUE(shownGrasps(scene, 0, {on_top}, config().camera, r.instances, r.image.depth).empty());
  EXPECT_THROW(shownGrasps(scene, 0, {on_top}, config().camera, cv::Mat(3, 3, CV_8UC1)), UsageError);
}
