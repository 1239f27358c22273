// Every geometry pair the collision world can form (robot box, cylinder or sphere against
// another robot shape or an obstacle box) collides when the shapes overlap and not when they
// are apart. FCL reports unsupported pairs as "no collision", so each pair type is checked.
#include <memory>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>

namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

bool collide(const Geometry& a, const Eigen::Isometry3d& ta, const Geometry& b, const Eigen::Isometry3d& tb) {
  fcl::CollisionRequestd req;
  fcl::CollisionResultd res;
  return fcl::collide(a.get(), ta, b.get(), tb, req, res) > 0;
}

Eigen::Isometry3d at(double x, double y, double z, double roll = 0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return t;
}

struct Shape {
  const char* name;
  Geometry geometry;
  double half_x;  ///< extent along x when placed with at(): where it ends
};

std::vector<Shape> shapes() {
  return {
      {"box", std::make_shared<fcl::Boxd>(0.1, 0.1, 0.1), 0.05},
      {"cylinder", std::make_shared<fcl::Cylinderd>(0.05, 0.2), 0.05},
      {"sphere", std::make_shared<fcl::Sphered>(0.05), 0.05},
  };
}

}  // namespace

TEST(FclPairs, EveryPairTypeCollidesWhenOverlappingAndNotWhenApart) {
  for (const Shape& a : shapes()) {
    for (const Shape& b : shapes()) {
      const double touch = a.half_x + b.half_x;
      // Rotations exercise the general (non axis-aligned) code paths, e.g. GJK for cylinders.
      for (double roll : {0.0, 0.7}) {
        EXPECT_TRUE(collide(a.geometry, at(0, 0, 0), b.geometry, at(touch - 0.01, 0, 0, roll)))
            << a.name << " vs " << b.name << " overlapping by 1 cm, roll " << roll;
        EXPECT_FALSE(collide(a.geometry, at(0, 0, 0), b.geometry, at(touch + 0.01, 0, 0, roll)))
            << a.name << " vs " << b.name << " 1 cm apart, roll " << roll;
      }
      // Deep overlap (one centre inside the other): still a collision for solids.
      EXPECT_TRUE(collide(a.geometry, at(0, 0, 0), b.geometry, at(0.001, 0, 0)))
          << a.name << " vs " << b.name << " concentric";
    }
  }
}

TEST(FclPairs, ThinBoxWallIsHitFromTheSide) {
  // Bin walls are 1 cm boxes; a cylinder (the wrist) against a wall must register.
  auto wall = std::make_shared<fcl::Boxd>(0.01, 0.3, 0.12);
  auto wrist = std::make_shared<fcl::Cylinderd>(0.045, 0.12);
  EXPECT_TRUE(collide(wall, at(0, 0, 0), wrist, at(0.045, 0, 0, 1.57)));
  EXPECT_FALSE(collide(wall, at(0, 0, 0), wrist, at(0.06, 0, 0, 1.57)));
}
