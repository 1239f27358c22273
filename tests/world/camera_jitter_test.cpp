// jitterCamera: heights and tilts within the bounds, every direction of tilt,
// the optical centre moved only vertically, same stream same camera, and no
// change (no draw) when both are 0.
#include "fewgrasp/world/camera_jitter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fewgrasp/world/renderer.h"

using namespace fewgrasp;
using namespace fewgrasp::world;

namespace {

double tiltDeg(const CameraModel& a, const CameraModel& b) {
  const double c = a.robotFromCamera().linear().col(2).dot(b.robotFromCamera().linear().col(2));
  return std::acos(std::min(1.0, c)) * 180.0 / M_PI;
}

}  // namespace

TEST(JitterCamera, StaysWithinTheBoundsAndFillsThem) {
  const CameraModel nominal = defaultCamera();
  Rng rng(11);
  double lo = 0, hi = 0, max_tilt = 0;
  int tilted_towards_plus_x = 0;
  for (int i = 0; i < 400; ++i) {
    const CameraModel c = jitterCamera(nominal, 0.04, 8.0, rng);
    const Eigen::Vector3d d = c.robotFromCamera().translation() - nominal.robotFromCamera().translation();
    EXPECT_NEAR(d.x(), 0.0, 1e-12);
    EXPECT_NEAR(d.y(), 0.0, 1e-12);
    EXPECT_LE(std::fabs(d.z()), 0.04);
    lo = std::min(lo, d.z());
    hi = std::max(hi, d.z());
    const double t = tiltDeg(c, nominal);
    EXPECT_LE(t, 8.0 + 1e-9);
    max_tilt = std::max(max_tilt, t);
    tilted_towards_plus_x += c.robotFromCamera().linear().col(2).x() > 0;
    // Still a rotation, and the image still looks down at the table (the
    // renderer accepts it).
    const Eigen::Matrix3d R = c.robotFromCamera().linear();
    EXPECT_TRUE((R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
    EXPECT_NO_THROW(Renderer{c});
  }
  EXPECT_LT(lo, -0.035);
  EXPECT_GT(hi, 0.035);
  EXPECT_GT(max_tilt, 7.5);
  // Tilted every way, not along one axis only.
  EXPECT_GT(tilted_towards_plus_x, 120);
  EXPECT_LT(tilted_towards_plus_x, 280);
}

TEST(JitterCamera, SameStreamSameCameraAndNoJitterNoChange) {
  const CameraModel nominal = defaultCamera();
  Rng a(5), b(5);
  EXPECT_TRUE(jitterCamera(nominal, 0.05, 5, a)
                  .robotFromCamera()
                  .isApprox(jitterCamera(nominal, 0.05, 5, b).robotFromCamera()));
  Rng c(5), untouched(5);
  const CameraModel same = jitterCamera(nominal, 0.0, 0.0, c);
  EXPECT_TRUE(same.robotFromCamera().isApprox(nominal.robotFromCamera()));
  EXPECT_EQ(c.next(), untouched.next());
}
