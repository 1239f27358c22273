// MJCF of a scene: which parts become primitives and which convex meshes, and that each keeps
// its mass, friction and place.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fewgrasp/physics/mjcf_scene.h"
#include "test_objects.h"

using namespace fewgrasp;
using namespace fewgrasp::execution::test;
using ::testing::HasSubstr;

TEST(MjcfScene, ARectangularPrismIsABoxWithItsMassAndFriction) {
  world::Scene s;
  s.add(block("b", 0.08, 0.03, 0.02, 500), {0.45, 0.1, 0.0, 0.0});
  std::vector<physics::PartGeoms> parts;
  const std::string xml = physics::sceneMjcf(s, execution::GripperModel{}, {}, &parts);
  EXPECT_THAT(xml, HasSubstr("<body name=\"obj0\" pos=\"0.45 0.1 0\""));
  EXPECT_THAT(xml, HasSubstr("name=\"obj0_part0_0\" type=\"box\" pos=\"0 0 0.01\""));
  EXPECT_THAT(xml, HasSubstr("size=\"0.04 0.015 0.01\" mass=\"0.024\" friction=\"0.6 "));
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].geoms, std::vector<std::string>{"obj0_part0_0"});
}

TEST(MjcfScene, ANonConvexOutlineIsSplitIntoConvexPiecesSharingItsMass) {
  world::ObjectModel m{"l", "l_bracket", {}, {}};
  m.parts.push_back(prism("leg", {{0, 0}, {0.06, 0}, {0.06, 0.02}, {0.02, 0.02}, {0.02, 0.05}, {0, 0.05}}, 0.01));
  m.points.push_back(point("leg", {0.01, 0.01}, 0.03));
  m.validate();
  world::Scene s;
  s.add(std::make_shared<const world::ObjectModel>(m), {0.45, 0.0, 0.0, 0.0});
  std::vector<physics::PartGeoms> parts;
  const std::string xml = physics::sceneMjcf(s, execution::GripperModel{}, {}, &parts);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].geoms.size(), 4u);  // six corners: four triangles
  EXPECT_THAT(xml, HasSubstr("type=\"mesh\""));
  EXPECT_THAT(xml, ::testing::Not(HasSubstr("type=\"box\" pos=\"0.03")));
}

TEST(MjcfScene, TheContactSettingsAreTheDefaultsOfEveryGeom) {
  physics::ContactSettings c;
  c.condim = 4;
  const std::string xml = physics::sceneMjcf(world::Scene{}, execution::GripperModel{}, c);
  EXPECT_THAT(xml, HasSubstr("<geom condim=\"4\" solref=\"0.01 1\" solimp=\"0.99 0.999 0.001\"/>"));
  EXPECT_THAT(xml, HasSubstr("cone=\"elliptic\" impratio=\"100\""));
  EXPECT_THAT(xml, HasSubstr("<flag multiccd=\"enable\"/>"));
  EXPECT_THAT(xml, HasSubstr("<exclude body1=\"finger_a\" body2=\"finger_b\"/>"));
}
