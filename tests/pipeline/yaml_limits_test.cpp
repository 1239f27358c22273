// Hostile YAML is refused in bounded time and memory, with the file and line: too large, too
// deep, or aliases that expand to more nodes than any configuration needs.
#include <unistd.h>

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fewgrasp/core/input_file.h"
#include "fewgrasp/pipeline/diagnostics.h"
#include "fewgrasp/pipeline/yaml_config.h"

using namespace fewgrasp;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

std::string errorOf(const std::string& text) {
  try {
    YamlConfig::parse(text, "hostile.yaml");
  } catch (const ValidationError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(YamlLimits, NestingDeeperThanTheBoundIsRefusedWithItsLine) {
  std::string deep = "a:\n";
  for (int i = 1; i <= kMaxYamlDepth + 2; ++i) deep += std::string(std::size_t(2 * i), ' ') + "a:\n";
  deep += std::string(std::size_t(2 * (kMaxYamlDepth + 3)), ' ') + "1\n";
  const std::string e = errorOf(deep);
  EXPECT_THAT(e, HasSubstr("hostile.yaml:"));
  EXPECT_THAT(e, HasSubstr("nested deeper than 64 levels"));
  EXPECT_EQ(errorOf("a:\n  b:\n    c: [1, [2, [3]]]\n"), "no error");
}

// "Billion laughs": nine levels of ten aliases each stand for 10^9 nodes.
TEST(YamlLimits, AliasesExpandingToTooManyNodesAreRefused) {
  std::string bomb = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 9; ++i) {
    const std::string prev = "*l" + std::to_string(i - 1);
    bomb += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [" + prev;
    for (int k = 1; k < 10; ++k) bomb += ", " + prev;
    bomb += "]\n";
  }
  EXPECT_THAT(errorOf(bomb), HasSubstr("expands to more than 1000000 nodes"));
  EXPECT_EQ(errorOf("base: &b {x: 1}\nuse: *b\n"), "no error");  // ordinary aliases still work
}

TEST(YamlLimits, DocumentOverTheSizeBoundIsRefusedBeforeParsing) {
  const std::string big = "k: '" + std::string(kMaxYamlFileBytes, 'x') + "'\n";
  EXPECT_THAT(errorOf(big), HasSubstr("expected at most 1 MiB"));
  const fs::path f = fs::temp_directory_path() / ("fewgrasp_big_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(f) << big;
  try {
    YamlConfig::load(f);
    ADD_FAILURE() << "a file over the bound loaded";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr(f.string()));
    EXPECT_THAT(std::string(e.what()), HasSubstr("at most 1 MiB"));
  }
  fs::remove(f);
}
