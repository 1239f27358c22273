// Every family's designated grasps: on the intended part, across it, with a width that fits.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "fewgrasp/core/error.h"
#include "fewgrasp/world/families.h"

using namespace fewgrasp;
using namespace fewgrasp::world;

namespace {

bool onAnyPart(const ObjectModel& m, const Eigen::Vector2d& p) {
  for (const auto& part : m.parts)
    if (part.topAt(p)) return true;
  return false;
}

// Length of the part's chord through p along unit direction d (contiguous, 0.25 mm steps).
double partChord(const Part& part, const Eigen::Vector2d& p, const Eigen::Vector2d& d) {
  double len = 0;
  for (double s : {-1.0, 1.0}) {
    double t = 0;
    while (t < 0.5 && part.topAt(p + s * (t + 0.00025) * d)) t += 0.00025;
    len += t;
  }
  return len;
}

// Extent of the whole object along the line through p with direction d (gaps included).
double objectExtent(const ObjectModel& m, const Eigen::Vector2d& p, const Eigen::Vector2d& d) {
  double lo = 0, hi = 0;
  for (double t = -0.4; t <= 0.4; t += 0.00025)
    if (onAnyPart(m, p + t * d)) { lo = std::min(lo, t); hi = std::max(hi, t); }
  return hi - lo;
}

}  // namespace

TEST(Families, AtLeastTenFamiliesWithDistinctNames) {
  const auto names = familyNames();
  EXPECT_GE(names.size(), 10u);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  EXPECT_THROW(family("no_such_family"), InputError);
}

TEST(Families, DesignatedGraspsLieOnTheIntendedPartAcrossItAndFit) {
  for (const auto& f : families()) {
    for (std::uint64_t seed = 0; seed < 12; ++seed) {
      Rng rng(seed * 7919 + 3);
      const ObjectModel m = f.build(f.name + "_x", rng);
      SCOPED_TRACE(f.name + " seed " + std::to_string(seed));
      ASSERT_NO_THROW(m.validate());
      EXPECT_EQ(m.family, f.name);
      ASSERT_FALSE(m.points.empty());
      for (const auto& dp : m.points) {
        const int pi = m.partIndex(dp.part);
        ASSERT_GE(pi, 0) << dp.part;
        const Part& part = m.parts[std::size_t(pi)];
        // On the part, and that part is the one seen from above there.
        const auto top = part.topAt(dp.position);
        ASSERT_TRUE(top.has_value());
        for (const auto& other : m.parts)
          if (auto t = other.topAt(dp.position)) {
            EXPECT_LE(*t, *top + 1e-9) << other.name << " covers " << dp.part;
          }
        EXPECT_GT(dp.width_m, 0.0);
        EXPECT_LE(dp.width_m, 0.085) << "wider than the gripper stroke";
        std::vector<double> angles = {dp.closing_angle_rad};
        if (dp.any_angle)
          for (int i = 1; i < 6; ++i) angles.push_back(dp.closing_angle_rad + i * M_PI / 6);
        for (double a : angles) {
          const Eigen::Vector2d d(std::cos(a), std::sin(a)), n(-d.y(), d.x());
          const double chord = partChord(part, dp.position, d);
          // The fingers open around the part with a little room, but not absurdly much.
          EXPECT_LE(chord, dp.width_m + 1e-3) << "part chord " << chord << " along the closing direction";
          EXPECT_LE(dp.width_m - chord, 0.03) << "opening much wider than the part";
          if (!dp.any_angle) {
            // Across: the closing direction is the narrow way of the part or of the object.
            const bool acrossPart = chord <= partChord(part, dp.position, n) + 1e-9;
            const bool acrossObject = objectExtent(m, dp.position, d) <= objectExtent(m, dp.position, n) + 1e-3;
            EXPECT_TRUE(acrossPart || acrossObject) << "closing direction runs along the part";
          }
        }
        if (dp.second_point) {
          // p2 lies on the object, or inside it where the object surrounds a hole or a cavity.
          bool enclosed = true;
          for (const Eigen::Vector2d& d : {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(0, -1)}) {
            bool hit = false;
            for (double t = 0; t < 0.06 && !hit; t += 0.0005) hit = onAnyPart(m, *dp.second_point + t * d);
            enclosed = enclosed && hit;
          }
          EXPECT_TRUE(onAnyPart(m, *dp.second_point) || enclosed) << "p2 off the object";
        }
      }
    }
  }
}

TEST(Families, InstancesOfAFamilyDiffer) {
  for (const auto& f : families()) {
    Rng a(1), b(2);
    const ObjectModel m1 = f.build("a", a), m2 = f.build("b", b);
    EXPECT_NE(m1.parts[0].area(), m2.parts[0].area()) << f.name;
  }
}

TEST(Families, SameRngSameObject) {
  for (const auto& f : families()) {
    Rng a(5), b(5);
    const ObjectModel m1 = f.build("a", a), m2 = f.build("a", b);
    ASSERT_EQ(m1.parts.size(), m2.parts.size());
    for (std::size_t i = 0; i < m1.parts.size(); ++i) {
      EXPECT_EQ(m1.parts[i].outline, m2.parts[i].outline) << f.name;
      EXPECT_EQ(m1.parts[i].appearance.primary, m2.parts[i].appearance.primary) << f.name;
    }
  }
}

TEST(Families, FamilySpecificPhysicsFlags) {
  Rng rng(3);
  const auto hammer = family("hammer").build("h", rng);
  const auto& head = hammer.parts[std::size_t(hammer.partIndex("head"))];
  const auto& handle = hammer.parts[std::size_t(hammer.partIndex("handle"))];
  EXPECT_GT(head.mass(), handle.mass()) << "the head must be the heavy end";
  EXPECT_GT(hammer.points[0].position.x(), 0.0) << "designated grasp nearer the head than the tail";
  const auto shuttle = family("shuttlecock").build("s", rng);
  EXPECT_TRUE(shuttle.parts[std::size_t(shuttle.partIndex("feathers"))].fragile);
  EXPECT_FALSE(shuttle.parts[std::size_t(shuttle.partIndex("cork"))].fragile);
  const auto bulb = family("light_bulb").build("b", rng);
  EXPECT_TRUE(bulb.parts[std::size_t(bulb.partIndex("glass"))].fragile);
  EXPECT_EQ(bulb.points[0].part, "base");
  const auto bottle = family("bottle").build("b", rng);
  EXPECT_TRUE(bottle.points[0].second_point.has_value()) << "bottles carry p2 (the head)";
}

TEST(ObjectModel, ValidateRejectsAPointOffItsPart) {
  Rng rng(4);
  ObjectModel m = family("ball").build("b", rng);
  m.points[0].position = {1.0, 1.0};
  EXPECT_THROW(m.validate(), UsageError);
  m = family("ball").build("b", rng);
  m.points[0].part = "nope";
  EXPECT_THROW(m.validate(), UsageError);
}

TEST(ObjectModel, ExtentIsTheBoundingBoxOfEveryPart) {
  ObjectModel m{"t", "test", {}, {}};
  Part a, b;
  a.outline = {{-0.10, -0.02}, {0.05, -0.02}, {0.05, 0.02}, {-0.10, 0.02}};
  b.outline = {{0.05, -0.05}, {0.20, -0.05}, {0.20, 0.03}};
  m.parts = {a, b};
  EXPECT_TRUE(m.extentSize().isApprox(Eigen::Vector2d(0.30, 0.08)));
  EXPECT_TRUE(m.extentCentre().isApprox(Eigen::Vector2d(0.05, -0.01)));
}

TEST(Part, DomeTopIsHighestAtTheCentreAndZeroAtTheRim) {
  Part p;
  for (int i = 0; i < 32; ++i) p.outline.emplace_back(0.03 * std::cos(i * M_PI / 16), 0.03 * std::sin(i * M_PI / 16));
  p.profile = {ProfileKind::Dome, 0.0, 0.05};
  EXPECT_NEAR(*p.topAt({0, 0}), 0.05, 1e-9);
  EXPECT_LT(*p.topAt({0.029, 0}), 0.02);
  EXPECT_FALSE(p.topAt({0.031, 0}).has_value());
  EXPECT_NEAR(p.volume(), p.area() * 0.05 * 2.0 / 3.0, 1e-12);
}

namespace {
// The inside of a box: the extent of its floor part.
Eigen::Vector2d insideOf(const ObjectModel& box) {
  for (const auto& p : box.parts)
    if (p.name == "floor") {
      Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
      for (const auto& v : p.outline) { lo = lo.cwiseMin(v); hi = hi.cwiseMax(v); }
      return hi - lo;
    }
  return Eigen::Vector2d::Zero();
}
}  // namespace

TEST(ContainerBox, ARequestTheFamilysDrawMeetsGivesExactlyTheFamilysBox) {
  Rng a(11), b(11);
  const ObjectModel family_box = family("box").build("b", a), sized = containerBox("b", 0.02, 0.02, b);
  ASSERT_EQ(family_box.parts.size(), sized.parts.size());
  for (std::size_t i = 0; i < sized.parts.size(); ++i) {
    EXPECT_EQ(family_box.parts[i].outline, sized.parts[i].outline);
    EXPECT_EQ(family_box.parts[i].appearance.primary, sized.parts[i].appearance.primary);
  }
}

TEST(ContainerBox, ALargerRequestGivesAnInsideAtLeastThatLargeWithTheFamilysWallsAndPoint) {
  Rng rng(3);
  const ObjectModel box = containerBox("b", 0.19, 0.13, rng, 0.09);
  const Eigen::Vector2d inside = insideOf(box);
  EXPECT_GE(inside.x(), 0.19 - 1e-12);
  EXPECT_GE(inside.y(), 0.13 - 1e-12);
  EXPECT_LT(inside.x(), 0.19 + 1e-3);
  EXPECT_NEAR(box.height(), 0.09, 1e-12);
  EXPECT_EQ(box.family, "box");
  EXPECT_EQ(box.parts.size(), 5u);
  ASSERT_EQ(box.points.size(), 1u);
  EXPECT_TRUE(box.points[0].second_point.has_value());
}

TEST(ContainerBox, AnInsideBeyondTheLargestBoxOrNegativeIsRefused) {
  Rng rng(3);
  EXPECT_THROW(containerBox("b", kMaxContainerInnerLength + 0.01, 0.1, rng), UsageError);
  EXPECT_THROW(containerBox("b", 0.1, kMaxContainerInnerWidth + 0.01, rng), UsageError);
  EXPECT_THROW(containerBox("b", 0.1, 0.1, rng, kMaxContainerWallHeight + 0.01), UsageError);
  EXPECT_THROW(containerBox("b", -0.01, 0.1, rng), UsageError);
  EXPECT_THROW(containerBox("b", std::nan(""), 0.1, rng), UsageError);
}
