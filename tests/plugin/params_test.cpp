#include <gtest/gtest.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/plugin/params.h"

using namespace fewgrasp;
using namespace fewgrasp::plugin;

TEST(ParamSchema, ExpectationDescribesTheConstraint) {
  ParamSchema s;
  s.number("threshold", 0.8, "confidence").range(0, 1);
  s.text("mode", std::string("rgbd"), "input").oneOf({"rgb", "rgbd"});
  s.integer("shots", 5, "shots").atLeast(1);
  EXPECT_EQ(s.find("threshold")->expectation(), "double in [0, 1]");
  EXPECT_EQ(s.find("mode")->expectation(), "string one of {rgb, rgbd}");
  EXPECT_EQ(s.find("shots")->expectation(), "int >= 1");
  EXPECT_EQ(s.names(), "threshold, mode, shots");
}

TEST(ParamSchema, DeclaringANameTwiceIsMisuse) {
  ParamSchema s;
  s.flag("a", true, "");
  EXPECT_THROW(s.flag("a", false, ""), UsageError);
}

TEST(Params, DefaultsAndTypedAccess) {
  ParamSchema s;
  s.integer("n", 3, "");
  s.numbers("xs", std::vector<double>{1.5, 2}, "");
  const Params p = Params::defaults(s);
  EXPECT_EQ(p.get<int>("n"), 3);
  EXPECT_DOUBLE_EQ(p.get<double>("n"), 3.0);  // ints read as double
  EXPECT_EQ(p.get<std::vector<double>>("xs").size(), 2u);
  EXPECT_THROW(p.get<std::string>("n"), UsageError);
  EXPECT_THROW(p.get<int>("missing"), UsageError);
}

TEST(Params, DefaultsOfASchemaWithARequiredParameterIsMisuse) {
  ParamSchema s;
  s.path("checkpoint", std::nullopt, "model file");
  EXPECT_THROW(Params::defaults(s), UsageError);
}
