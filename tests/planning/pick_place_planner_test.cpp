// The planning service: full pick and place in free and cluttered scenes, typed failures.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "fewgrasp/core/error.h"
#include "fewgrasp/planning/box_scene.h"
#include "fewgrasp/planning/dense_validator.h"
#include "fewgrasp/planning/pick_place_planner.h"
#include "fewgrasp/planning/plan_picture.h"

using namespace fewgrasp;
using namespace fewgrasp::planning;

namespace {

std::shared_ptr<const robot::RobotConfig> cell() {
  static const auto c = std::make_shared<const robot::RobotConfig>(
      robot::RobotConfig::load(robot::RobotConfig::defaultUr5File()));
  return c;
}

/// These tests judge paths, not speed (speed targets live in bench/ and `plan --benchmark`):
/// each joint leg may take 30 s instead of the default 1 s of wall time, so that a loaded
/// machine or the sanitizer build (several times slower) finds the same seeded path.
PlannerSettings untimedSettings() {
  PlannerSettings s;
  s.timeout = 30.0;
  return s;
}

const PickPlacePlanner& planner() {
  static const PickPlacePlanner p(cell(), untimedSettings());
  return p;
}

constexpr double kPiOver2 = 1.5707963267948966;

InstanceGrasp graspAt(double x, double y, double z, double yaw = 0.3, double width = 0.04) {
  InstanceGrasp g;
  g.position = {x, y, z};
  g.yaw_rad = yaw;
  g.width_m = width;
  return g;
}

/// Every leg valid for the independent validator, and each leg starts where the last ended.
void expectValid(const PickPlacePlan& plan, const RgbdImage* scene, const InstanceGrasp& grasp) {
  ASSERT_TRUE(plan.ok()) << toString(plan.status) << ": " << plan.reason;
  const PickPlacePlanner& p = planner();
  const collision::CollisionWorld before = p.sceneWorld(scene);
  InstanceGrasp held = grasp;
  // The planner may have turned the grasp by pi (same grasp for a parallel gripper).
  const Eigen::Isometry3d tcp = robot::tcpPose(*cell()->model, plan.legs[1].points.back().q);
  held.yaw_rad = std::atan2(tcp.linear()(1, 0), tcp.linear()(0, 0));
  const collision::CollisionWorld after = p.sceneWorld(scene, &held);
  const DenseValidator v(before);
  bool grasped = false;
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    const LegTrajectory& leg = plan.legs[i];
    if (leg.name == "close") grasped = true;
    const ValidationResult r = v.validateLeg(leg, grasped ? after : before);
    EXPECT_TRUE(r.valid) << r.reason;
    if (i > 0) {
      EXPECT_LT((leg.points.front().q - plan.legs[i - 1].points.back().q).norm(), 1e-9) << leg.name;
      EXPECT_NEAR(leg.points.front().opening, plan.legs[i - 1].points.back().opening, 1e-12) << leg.name;
    }
  }
}

}  // namespace

TEST(PickPlacePlanner, FullPickAndPlaceOnAnEmptyTable) {
  PickPlaceRequest req;
  req.grasp = graspAt(0.45, 0.05, 0.03);
  const PickPlacePlan plan = planner().plan(req);
  ASSERT_TRUE(plan.ok()) << plan.reason;
  std::vector<std::string> names;
  for (const auto& l : plan.legs) names.push_back(l.name);
  EXPECT_THAT(names, ::testing::ElementsAre("approach", "descend", "close", "lift", "transport", "place", "release"));
  expectValid(plan, nullptr, req.grasp);
  // The descent ends at the grasp: TCP on the point, tool z down, closing axis at the yaw.
  const Eigen::Isometry3d tcp = robot::tcpPose(*cell()->model, plan.legs[1].points.back().q);
  EXPECT_LT((tcp.translation() - req.grasp.position).norm(), 1e-9);
  EXPECT_NEAR(tcp.linear()(2, 2), -1.0, 1e-9);
  const double yaw = std::atan2(tcp.linear()(1, 0), tcp.linear()(0, 0));
  EXPECT_LT(std::abs(std::sin(yaw - req.grasp.yaw_rad)), 1e-9);
  // Descent is a straight vertical line.
  for (const auto& p : plan.legs[1].points) {
    const Eigen::Vector3d t = robot::tcpPose(*cell()->model, p.q).translation();
    EXPECT_LT((t.head<2>() - req.grasp.position.head<2>()).norm(), 1e-6);
  }
  // Released above the bin.
  const Eigen::Vector3d release = robot::tcpPose(*cell()->model, plan.legs.back().points.back().q).translation();
  EXPECT_LT((release.head<2>() - cell()->bin.centre.head<2>()).norm(), 1e-6);
  EXPECT_GT(plan.tcp_path_length, 0.5);
  EXPECT_NEAR(plan.legs[2].points.back().opening, 0.04, 1e-12);
}

TEST(PickPlacePlanner, GraspsBetweenBoxesInAClutteredScene) {
  Rng rng(5);
  const auto boxes = generateBoxScene(rng, *cell());
  ASSERT_GE(boxes.size(), 4u);
  const RgbdImage image = renderBoxes(boxes, cell()->camera);
  int planned = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    PickPlaceRequest req;
    req.grasp = graspAcross(boxes[i]);
    req.scene = &image;
    req.seed = i;
    const PickPlacePlan plan = planner().plan(req);
    if (plan.status == PlanningStatus::NoIk) continue;
    expectValid(plan, &image, req.grasp);
    ++planned;
  }
  EXPECT_GT(planned, 0);
}

TEST(PickPlacePlanner, SameSeedGivesTheSamePlan) {
  Rng rng(8);
  const auto boxes = generateBoxScene(rng, *cell());
  const RgbdImage image = renderBoxes(boxes, cell()->camera);
  PickPlaceRequest req;
  req.grasp = graspAcross(boxes[0]);
  req.scene = &image;
  req.seed = 99;
  const PickPlacePlan a = planner().plan(req);
  const PickPlacePlan b = planner().plan(req);
  ASSERT_EQ(a.status, b.status);
  ASSERT_EQ(a.legs.size(), b.legs.size());
  for (std::size_t i = 0; i < a.legs.size(); ++i) {
    ASSERT_EQ(a.legs[i].points.size(), b.legs[i].points.size()) << a.legs[i].name;
    for (std::size_t k = 0; k < a.legs[i].points.size(); ++k)
      EXPECT_EQ(a.legs[i].points[k].q, b.legs[i].points[k].q);
  }
}

TEST(PickPlacePlanner, UnreachableGraspIsNoIk) {
  PickPlaceRequest req;
  req.grasp = graspAt(1.4, 0.0, 0.03);
  const PickPlacePlan plan = planner().plan(req);
  EXPECT_EQ(plan.status, PlanningStatus::NoIk);
  EXPECT_THAT(plan.reason, ::testing::HasSubstr("no IK"));
  EXPECT_TRUE(plan.legs.empty());
}

TEST(PickPlacePlanner, GraspWiderThanTheStrokeIsInvalid) {
  PickPlaceRequest req;
  req.grasp = graspAt(0.45, 0.0, 0.03, 0.0, 0.09);
  const PickPlacePlan plan = planner().plan(req);
  EXPECT_EQ(plan.status, PlanningStatus::InvalidRequest);
  EXPECT_THAT(plan.reason, ::testing::HasSubstr("stroke"));
}

TEST(PickPlacePlanner, StartInCollisionIsReported) {
  PickPlaceRequest req;
  req.grasp = graspAt(0.45, 0.0, 0.03);
  // TCP 2 cm into the table.
  req.start = *planner().kinematics().nearest(planner().flangeFor(PickPlacePlanner::topDownTcp({0.4, 0.1, -0.02}, 0)),
                                              cell()->home);
  const PickPlacePlan plan = planner().plan(req);
  EXPECT_EQ(plan.status, PlanningStatus::StartInCollision);
  EXPECT_THAT(plan.reason, ::testing::HasSubstr("table"));
}

TEST(PickPlacePlanner, GraspInsideABlockIsGoalInCollisionOrBlockedDescent) {
  // A wide block: the fingers cannot straddle it at this opening.
  const auto block = collision::makeBox("block", {0.45, 0.0, 0.05}, {0.12, 0.12, 0.10});
  const RgbdImage image = renderBoxes({block}, cell()->camera);
  PickPlaceRequest req;
  req.grasp = graspAt(0.45, 0.0, 0.08);
  req.scene = &image;
  const PickPlacePlan plan = planner().plan(req);
  EXPECT_THAT(plan.status, ::testing::AnyOf(PlanningStatus::GoalInCollision, PlanningStatus::CartesianPathFailed));
  EXPECT_FALSE(plan.reason.empty());
}

TEST(PickPlacePlanner, BadSettingNamesItsValueAndConstraint) {
  PlannerSettings s;
  s.validity_resolution = 0;
  EXPECT_THROW(PickPlacePlanner p(cell(), s), InputError);
  s = PlannerSettings{};
  s.planner = "NoSuchPlanner";
  try {
    PickPlacePlanner p(cell(), s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("'NoSuchPlanner' is unknown"));
  }
}

TEST(PickPlacePlanner, AnyOmplPlannerByNameCanPlan) {
  PlannerSettings s = untimedSettings();
  s.planner = "BiTRRT";
  const PickPlacePlanner p(cell(), s);
  PickPlaceRequest req;
  req.grasp = graspAt(0.5, -0.1, 0.04);
  req.approach_only = true;
  const PickPlacePlan plan = p.plan(req);
  EXPECT_TRUE(plan.ok()) << plan.reason;
  EXPECT_EQ(plan.legs.size(), 2u);
}

TEST(PickPlacePlanner, NoPathWithinTheTimeoutIsTimeout) {
  // Start and goal on either side of a tall wall: no straight connection, and far too little
  // time to find the detour.
  PlannerSettings s;
  s.timeout = 1e-4;
  const PickPlacePlanner p(cell(), s);
  const auto& k = p.kinematics();
  const ArmJoints a = *k.nearest(p.flangeFor(PickPlacePlanner::topDownTcp({0.40, 0.20, 0.10}, 0)), cell()->home);
  const ArmJoints b = *k.nearest(p.flangeFor(PickPlacePlanner::topDownTcp({0.40, -0.20, 0.10}, 0)), a);
  const auto wall = collision::makeBox("wall", {0.40, 0.0, 0.15}, {0.5, 0.01, 0.3});
  const auto world = p.fixedWorld().withScene({wall});
  const auto leg = p.planJointLeg("approach", world, a, b, 0.05, 1);
  EXPECT_EQ(leg.status, PlanningStatus::Timeout) << leg.reason;
  EXPECT_THAT(leg.reason, ::testing::HasSubstr("found no path within"));
}

TEST(PickPlacePlanner, JointLegAroundAWallIsFoundAndDenselyValid) {
  const PickPlacePlanner& p = planner();
  const auto& k = p.kinematics();
  const ArmJoints a = *k.nearest(p.flangeFor(PickPlacePlanner::topDownTcp({0.40, 0.20, 0.10}, 0)), cell()->home);
  const ArmJoints b = *k.nearest(p.flangeFor(PickPlacePlanner::topDownTcp({0.40, -0.20, 0.10}, 0)), a);
  const auto wall = collision::makeBox("wall", {0.40, 0.0, 0.15}, {0.5, 0.01, 0.3});
  const auto world = p.fixedWorld().withScene({wall});
  const auto leg = p.planJointLeg("approach", world, a, b, 0.05, 1);
  ASSERT_EQ(leg.status, PlanningStatus::Success) << leg.reason;
  const DenseValidator v(world);
  const ValidationResult r = v.validateLeg(leg.trajectory, world);
  EXPECT_TRUE(r.valid) << r.reason;
}

// A tall object grasped near its top hangs 10 cm below the TCP: the arm and gripper alone fit
// into the bin at the release height, but an object 24 cm wide does not fit between its walls.
TEST(PickPlacePlanner, HeldObjectTooWideForTheBinIsRefusedThoughTheArmAloneFits) {
  PickPlaceRequest req;
  req.grasp = graspAt(0.45, 0.05, 0.10);
  const PickPlacePlan arm_only = planner().plan(req);
  ASSERT_TRUE(arm_only.ok()) << arm_only.reason;
  HeldObject slim;
  slim.radius = 0.03;
  slim.bottom_z = -0.10;
  slim.top_z = 0.02;
  req.held_object = slim;
  const PickPlacePlan with_slim = planner().plan(req);
  ASSERT_TRUE(with_slim.ok()) << with_slim.reason;
  EXPECT_TRUE(validatePlan(planner(), req, with_slim, DenseValidator(planner().fixedWorld())).valid);
  HeldObject wide = slim;
  wide.radius = 0.12;  // the bin is 20 cm across inside its 1 cm walls
  req.held_object = wide;
  const PickPlacePlan refused = planner().plan(req);
  EXPECT_FALSE(refused.ok());
  EXPECT_EQ(refused.failed_leg, "transport");
  EXPECT_THAT(refused.reason, ::testing::HasSubstr("held object"));
  EXPECT_THAT(refused.reason, ::testing::HasSubstr("bin"));
  // The independent validator, given what is held, refuses the arm-only plan too.
  const ValidationResult v = validatePlan(planner(), req, arm_only, DenseValidator(planner().fixedWorld()));
  EXPECT_FALSE(v.valid);
  EXPECT_THAT(v.reason, ::testing::HasSubstr("held object hits bin"));
}

// A long bar grasped across one end: after the lift the rest of the bar (beyond the small
// rectangle cleared around the fingers) is still in the heightmap, under the carried bar; the
// planner takes the held object's whole footprint out of the scene, so it is not its own
// obstacle, while other clutter stays.
TEST(PickPlacePlanner, HeldObjectsOwnFootprintIsNoObstacleOnceLifted) {
  const auto bar = collision::makeBox("bar", {0.45, 0.0, 0.07}, {0.20, 0.04, 0.14});
  const RgbdImage image = renderBoxes({bar}, cell()->camera);
  PickPlaceRequest req;
  req.grasp = graspAt(0.38, 0.0, 0.12, kPiOver2, 0.04);  // closing across the bar, 3 cm from its end
  req.scene = &image;
  HeldObject h;
  // Footprint centre 7 cm along +x from the grasp: in the grasp frame (x along the yaw, +y), that is -y.
  h.centre_xy = Eigen::Vector2d(0.0, -0.07);
  h.radius = 0.105;
  h.bottom_z = -0.12;
  h.top_z = 0.02;
  req.held_object = h;
  // Released high above the bin: the bar, 21 cm across its footprint circle, does not fit in.
  req.place = Eigen::Vector3d(cell()->bin.centre.x(), cell()->bin.centre.y(), 0.30);
  const PickPlacePlan plan = planner().plan(req);
  ASSERT_TRUE(plan.ok()) << plan.reason;
  EXPECT_TRUE(validatePlan(planner(), req, plan, DenseValidator(planner().fixedWorld())).valid);
  // Without clearing the footprint, the start of the transport collides with the bar's far end.
  InstanceGrasp held = req.grasp;
  const Eigen::Isometry3d tcp = robot::tcpPose(*cell()->model, plan.legs[2].points.front().q);
  held.yaw_rad = std::atan2(tcp.linear()(1, 0), tcp.linear()(0, 0));
  const auto uncleared = planner().carryingWorld(planner().sceneWorld(&image, &held), h, req.grasp, held.yaw_rad);
  collision::CollisionData data(*cell()->model);
  collision::CollisionReport report;
  EXPECT_TRUE(uncleared.inCollision(data, plan.legs[4].points.front().q, plan.legs[4].points.front().opening, &report));
  EXPECT_EQ(report.first, "held object");
}

TEST(BoxScene, SameSeedSameSceneAndDepthSeesTheBoxTops) {
  Rng a(21), b(21);
  const auto s1 = generateBoxScene(a, *cell());
  const auto s2 = generateBoxScene(b, *cell());
  ASSERT_EQ(s1.size(), s2.size());
  for (std::size_t i = 0; i < s1.size(); ++i) EXPECT_TRUE(s1[i].pose.isApprox(s2[i].pose) && s1[i].size == s2[i].size);
  const RgbdImage img = renderBoxes(s1, cell()->camera);
  const auto& box = s1[0];
  const Eigen::Vector3d top = box.pose.translation() + Eigen::Vector3d(0, 0, 0.5 * box.size.z());
  const Eigen::Vector2d px = cell()->camera.robotToPixel(top);
  // Depth at the top centre is the camera height above the top (camera looks straight down).
  EXPECT_NEAR(img.depthAt(px.x(), px.y()), 0.6 - box.size.z(), 1e-4);
  // A table pixel far from every box: the table at 0.6 m, seen obliquely at the corner.
  EXPECT_GT(img.depthAt(0, 0), 0.6);
}

TEST(PlanPicture, DrawsBothViewsWithThePath) {
  PickPlaceRequest req;
  req.grasp = graspAt(0.45, 0.05, 0.03);
  const PickPlacePlan plan = planner().plan(req);
  ASSERT_TRUE(plan.ok());
  const cv::Mat img = drawPlan(planner().fixedWorld(), plan, cell()->workspace_x, cell()->workspace_y);
  EXPECT_EQ(img.type(), CV_8UC3);
  EXPECT_EQ(img.cols, 2 * img.rows);
  // The approach leg's colour (red) appears in both halves.
  cv::Mat red;
  cv::inRange(img, cv::Scalar(220, 70, 50), cv::Scalar(240, 90, 70), red);
  EXPECT_GT(cv::countNonZero(red(cv::Rect(0, 0, img.cols / 2, img.rows))), 50);
  EXPECT_GT(cv::countNonZero(red(cv::Rect(img.cols / 2, 0, img.cols / 2, img.rows))), 50);
}
