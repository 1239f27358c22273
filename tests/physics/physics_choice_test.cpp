// The executors' `physics` parameter: its default, its accepted names and the error on any other.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/pipeline/yaml_config.h"
#include "fewgrasp/physics/physics_choice.h"

using namespace fewgrasp;
using ::testing::HasSubstr;

namespace {
plugin::ParamSchema schema() {
  plugin::ParamSchema s;
  physics::addPhysicsParam(s);
  return s;
}
}  // namespace

TEST(PhysicsChoice, TheHandWrittenModelIsTheDefault) {
  const auto p = plugin::Params::defaults(schema());
  EXPECT_EQ(physics::graspEvaluatorFrom(p)->name(), "rules");
}

TEST(PhysicsChoice, MujocoIsSelectedByName) {
  auto cfg = YamlConfig::parse("p:\n  physics: mujoco\n", "/cfg/run.yaml");
  const auto p = cfg.readParams(schema(), cfg.root()["p"], "p");
  ASSERT_TRUE(cfg.problems().empty());
  EXPECT_EQ(physics::graspEvaluatorFrom(p)->name(), "mujoco");
}

TEST(PhysicsChoice, AnUnknownPhysicsNamesTheFileLineValueAndTheChoices) {
  auto cfg = YamlConfig::parse("p:\n  physics: bullet\n", "/cfg/run.yaml");
  cfg.readParams(schema(), cfg.root()["p"], "p");
  ASSERT_EQ(cfg.problems().size(), 1u);
  EXPECT_THAT(cfg.problems()[0].format(),
              HasSubstr("/cfg/run.yaml:2:12: p.physics: value 'bullet' is not allowed; expected string one of {rules, "
                        "mujoco}"));
  try {
    physics::makeGraspEvaluator("bullet");
    FAIL() << "bullet accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("physics = 'bullet'; expected one of rules, mujoco"));
  }
}
