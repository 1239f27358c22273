// The ompl_ur5 planner plugin: parameters from YAML, planning through the MotionPlanner
// interface, loading through the registry.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fewgrasp/pipeline/yaml_config.h"
#include "fewgrasp/plugin/registry.h"
#include "ompl_ur5_planner.h"

using namespace fewgrasp;

namespace {

plugin::Params paramsFrom(const std::string& yaml) {
  YamlConfig cfg = YamlConfig::parse(yaml, "planner.yaml");
  plugin::Params p = cfg.readParams(ompl_ur5::OmplUr5Planner::schema(), cfg.root(), "planner.params");
  cfg.throwIfProblems();
  return p;
}

}  // namespace

TEST(OmplUr5, DefaultsPlanRrtConnectExplicitlyAndPlanThroughTheInterface) {
  const ompl_ur5::OmplUr5Planner planner(plugin::Params::defaults(ompl_ur5::OmplUr5Planner::schema()));
  EXPECT_THAT(planner.describe(), ::testing::HasSubstr("RRTConnect"));
  EXPECT_EQ(planner.service().settings().validity_resolution, 0.01);
  const MotionPlanner& base = planner;
  planning::PickPlaceRequest req;
  req.grasp.position = {0.45, -0.05, 0.03};
  req.grasp.width_m = 0.03;
  const planning::PickPlacePlan plan = base.planPickPlace(req);
  EXPECT_TRUE(plan.ok()) << plan.reason;
  EXPECT_EQ(plan.legs.size(), 7u);
}

TEST(OmplUr5, PlannerAndSettingsComeFromYaml) {
  const plugin::Params p = paramsFrom("planner: PRM\ntimeout: 0.5\nvalidity_resolution: 0.005\napproach_height: 0.12\n");
  const ompl_ur5::OmplUr5Planner planner(p);
  EXPECT_EQ(planner.service().settings().planner, "PRM");
  EXPECT_EQ(planner.service().settings().timeout, 0.5);
  EXPECT_EQ(planner.service().settings().validity_resolution, 0.005);
  EXPECT_EQ(planner.service().settings().approach_height, 0.12);
}

TEST(OmplUr5, UnknownPlannerNameIsAYamlErrorWithTheChoices) {
  try {
    paramsFrom("planner: RRTConect\n");
    FAIL();
  } catch (const ValidationError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("planner.yaml:1"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("'RRTConect'"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("RRTConnect"));
  }
}

// The probe's `planner timeout: nan` was caught only when the planner ran; it is a validation
// error of the file, like a NaN in any other number of the plugin.
TEST(OmplUr5, NonFiniteTimeoutIsRefusedAtValidationNamingFileLineAndKey) {
  // strtod's spellings are refused as not finite; YAML's own (.nan, .inf) and an overflowing
  // 1e999 as not a number: each with the key named.
  for (const std::string bad : {"nan", "inf", "-inf", ".nan", ".inf", "1e999"}) {
    try {
      paramsFrom("planner: RRTConnect\ntimeout: " + bad + "\n");
      ADD_FAILURE() << "timeout: " << bad << " was accepted";
    } catch (const ValidationError& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("planner.yaml:2"));
      EXPECT_THAT(e.what(), ::testing::HasSubstr("planner.params.timeout: value '" + bad + "' is not a "));
      if (bad.find_first_of(".e") == std::string::npos) EXPECT_THAT(e.what(), ::testing::HasSubstr("is not a finite number"));
    }
  }
  EXPECT_THROW(paramsFrom("validity_resolution: nan\n"), ValidationError);
}

TEST(OmplUr5, BadDepthImageIsAnInvalidRequestNotAnException) {
  const ompl_ur5::OmplUr5Planner planner(plugin::Params::defaults(ompl_ur5::OmplUr5Planner::schema()));
  RgbdImage broken;  // empty images, default camera
  planning::PickPlaceRequest req;
  req.grasp.position = {0.45, 0.0, 0.03};
  req.grasp.width_m = 0.03;
  req.scene = &broken;
  const planning::PickPlacePlan plan = planner.planPickPlace(req);
  EXPECT_EQ(plan.status, planning::PlanningStatus::InvalidRequest);
  EXPECT_FALSE(plan.reason.empty());
}

TEST(OmplUr5, RegistryLoadsThePluginLibrary) {
  const plugin::Registry reg({std::filesystem::path(FEWGRASP_BINARY_DIR) / "lib" / "fewgrasp" / "plugins"});
  const auto planner = reg.create<MotionPlanner>(
      "ompl_ur5", plugin::Params::defaults(reg.find(plugin::PluginKind::Planner, "ompl_ur5").registration.params));
  ASSERT_TRUE(planner);
  EXPECT_THAT(planner->describe(), ::testing::HasSubstr("ompl_ur5"));
}
