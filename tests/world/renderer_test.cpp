// Rendering: camera convention, depth of surfaces, occlusion, visibility, noise, determinism.
#include <gtest/gtest.h>

#include <memory>

#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/error.h"
#include "fewgrasp/world/renderer.h"

using namespace fewgrasp;
using namespace fewgrasp::world;

namespace {

std::shared_ptr<const ObjectModel> box(const std::string& id, double half, double height,
                                       cv::Vec3b colour = {200, 30, 30}) {
  auto m = std::make_shared<ObjectModel>();
  m->id = id;
  m->family = "test_box";
  Part p;
  p.name = "body";
  p.outline = {{-half, -half}, {half, -half}, {half, half}, {-half, half}};
  p.profile = {ProfileKind::Prism, 0.0, height};
  p.appearance.primary = colour;
  m->parts.push_back(p);
  DesignatedPoint d;
  d.part = "body";
  m->points.push_back(d);
  return m;
}

}  // namespace

TEST(Camera, DefaultCameraFollowsTheFixedConvention) {
  const CameraModel cam = defaultCamera();
  EXPECT_EQ(cam.intrinsics().width, 448);
  EXPECT_DOUBLE_EQ(cam.intrinsics().fx, 680);
  const Eigen::Vector2d centre = cam.robotToPixel({0.45, 0.0, 0.0});
  EXPECT_NEAR(centre.x(), 224, 1e-9);
  EXPECT_NEAR(centre.y(), 224, 1e-9);
  // Image top is far from the robot (larger x); image +u is robot -y.
  EXPECT_LT(cam.robotToPixel({0.55, 0.0, 0.0}).y(), 224);
  EXPECT_GT(cam.robotToPixel({0.45, -0.05, 0.0}).x(), 224);
  // About 0.88 mm per pixel on the table.
  EXPECT_NEAR(cam.pixelsToMetres(1.0, 0.60), 0.000882, 0.00001);
  EXPECT_NEAR(cam.depthOf({0.45, 0.0, 0.0}), 0.60, 1e-12);
}

TEST(Renderer, RefusesACameraThatDoesNotLookDown) {
  PinholeIntrinsics k{680, 680, 224, 224, 448, 448};
  EXPECT_THROW(Renderer(CameraModel(k, Eigen::Isometry3d::Identity())), InputError);
}

TEST(Renderer, EmptyTableDepthIsTheCameraHeightAtTheCentre) {
  const Renderer r(defaultCamera());
  const RenderResult out = r.render(Scene{});
  ASSERT_EQ(out.image.rgb.type(), CV_8UC3);
  ASSERT_EQ(out.image.depth.type(), CV_32FC1);
  EXPECT_NEAR(out.image.depth.at<float>(224, 224), 0.60, 1e-5);
  EXPECT_EQ(cv::countNonZero(out.instances), 0);
  EXPECT_NO_THROW(out.image.validate());
}

TEST(Renderer, BoxAppearsWhereTheCameraProjectsItWithItsTopDepth) {
  const Renderer r(defaultCamera());
  Scene s;
  s.add(box("a", 0.02, 0.05), {0.50, 0.05, 0.3, 0.0});
  const RenderResult out = r.render(s);
  const Eigen::Vector2d px = r.camera().robotToPixel({0.50, 0.05, 0.05});
  EXPECT_EQ(out.instances.at<std::uint8_t>(int(px.y()), int(px.x())), 1);
  EXPECT_NEAR(out.image.depth.at<float>(int(px.y()), int(px.x())), 0.55, 1e-4);
  EXPECT_EQ(out.image.rgb.at<cv::Vec3b>(int(px.y()), int(px.x())), cv::Vec3b(200, 30, 30));
  // The top face's centroid in the instance map is the projected centre.
  const cv::Moments mo = cv::moments(out.instances == 1, true);
  EXPECT_NEAR(mo.m10 / mo.m00, px.x(), 3.0);  // walls seen from the side shift it a little
  EXPECT_NEAR(mo.m01 / mo.m00, px.y(), 3.0);
  EXPECT_NEAR(out.visibility[0].fraction(), 1.0, 1e-9);
  // A 4 cm square at 0.55 m is about 49 px across on its top face.
  EXPECT_NEAR(std::sqrt(double(out.visibility[0].visible_px)), 0.04 * 680 / 0.55, 5.0);
}

TEST(Renderer, HigherObjectOccludesTheLowerOne) {
  const Renderer r(defaultCamera());
  Scene s;
  s.add(box("low", 0.03, 0.02, {20, 200, 20}), {0.45, 0.0, 0.0, 0.0});
  s.add(box("high", 0.015, 0.02, {20, 20, 200}), {0.45, 0.0, 0.0, 0.02});  // resting on "low"
  const RenderResult out = r.render(s);
  EXPECT_EQ(out.instances.at<std::uint8_t>(224, 224), 2);
  EXPECT_NEAR(out.image.depth.at<float>(224, 224), 0.56, 1e-4);
  const Eigen::Vector2d edge = r.camera().robotToPixel({0.45, 0.025, 0.02});
  EXPECT_EQ(out.instances.at<std::uint8_t>(int(edge.y()), int(edge.x())), 1);
  EXPECT_NEAR(out.image.depth.at<float>(int(edge.y()), int(edge.x())), 0.58, 1e-4);
  EXPECT_LT(out.visibility[0].fraction(), 0.9);
  EXPECT_GT(out.visibility[1].fraction(), 0.99);
  // Painting order must not matter: the same scene with the objects listed the other way.
  Scene t;
  t.add(box("high", 0.015, 0.02, {20, 20, 200}), {0.45, 0.0, 0.0, 0.02});
  t.add(box("low", 0.03, 0.02, {20, 200, 20}), {0.45, 0.0, 0.0, 0.0});
  EXPECT_EQ(r.render(t).instances.at<std::uint8_t>(224, 224), 1);
}

TEST(Renderer, SameSceneSameNoiseSeedGiveIdenticalImages) {
  const Renderer r(defaultCamera());
  Scene s;
  s.add(box("a", 0.02, 0.04), {0.40, -0.05, 0.5, 0.0});
  NoiseOptions n;
  n.shadows = true;
  n.depth_noise_m = 0.003;
  n.depth_hole_fraction = 0.02;
  n.lighting = 0.4;
  n.background_change = true;
  Rng a(9), b(9);
  const RenderResult x = r.render(s, n, a), y = r.render(s, n, b);
  EXPECT_EQ(cv::norm(x.image.rgb, y.image.rgb, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(x.image.depth, y.image.depth, cv::NORM_INF), 0.0);
  // Noise changes the pixels, never the labels.
  const RenderResult clean = r.render(s);
  EXPECT_GT(cv::norm(x.image.rgb, clean.image.rgb, cv::NORM_L1), 0.0);
  EXPECT_EQ(cv::norm(x.instances, clean.instances, cv::NORM_INF), 0.0);
  const double holes = 1.0 - double(cv::countNonZero(x.image.depth)) / double(x.image.depth.total());
  EXPECT_GT(holes, 0.01);
  EXPECT_LT(holes, 0.05);
}

TEST(NoiseOptions, ValidateNamesTheOptionAndRange) {
  NoiseOptions n;
  n.lighting = 3;
  try {
    n.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("noise.lighting = 3"), std::string::npos) << e.what();
  }
}
