// Two runs' results.csv paired by episode id: rates with intervals and McNemar's exact test.
#include <gtest/gtest.h>

#include <filesystem>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/evaluation/paired_runs.h"

using namespace fewgrasp;
using namespace fewgrasp::evaluation;

namespace {
std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::path(FEWGRASP_BINARY_DIR) / "test-out" / "paired_runs";
  std::filesystem::create_directories(dir);
  writeTextAtomically(dir / name, text);
  return dir / name;
}
}  // namespace

TEST(PairedRuns, EpisodesArePairedByIdAndTestedOnTheDiscordantOnes) {
  const auto a = readRunOutcomes(write("a.csv",
                                       "episode,id,success,attempts,message\n"
                                       "0,s/0,1,1,\"ok, held\"\n1,s/1,1,2,ok\n2,s/2,1,1,ok\n3,s/3,0,3,no\n4,s/4,1,1,x\n"));
  const auto b = readRunOutcomes(write("b.csv",
                                       "episode,id,success,message\n"
                                       "0,s/1,0,no\n1,s/0,0,no\n2,s/2,0,no\n3,s/3,1,ok\n4,s/9,1,ok\n"));
  const PairedRuns r = pairRuns(a, b);
  EXPECT_EQ(r.test.trials, 4u);  // s/4 and s/9 have no partner
  EXPECT_EQ(r.only_in_a, 1u);
  EXPECT_EQ(r.only_in_b, 1u);
  EXPECT_EQ(r.a.successes, 3u);
  EXPECT_EQ(r.b.successes, 1u);
  EXPECT_EQ(r.test.a_only, 3u);
  EXPECT_EQ(r.test.b_only, 1u);
  EXPECT_NEAR(r.test.p_value, 0.625, 1e-12);  // 2 * P(X <= 1), X ~ Bin(4, 1/2)
  const std::string table = formatPairedRuns(r, "new", "old");
  EXPECT_NE(table.find("| A: new | 75.0 %"), std::string::npos) << table;
  EXPECT_NE(table.find("p = 0.625"), std::string::npos) << table;
}

TEST(PairedRuns, BadResultFilesAreInputErrorsNamingFileAndLine) {
  try {
    readRunOutcomes(write("bad.csv", "episode,id,success\n0,s/0,1\n1,s/1,yes\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3: success = 'yes'; expected 0 or 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readRunOutcomes(write("noid.csv", "episode,success\n0,1\n")), InputError);
  EXPECT_THROW(readRunOutcomes(write("dup.csv", "episode,id,success\n0,s,1\n1,s,0\n")), InputError);
  const auto a = readRunOutcomes(write("x.csv", "episode,id,success\n0,x,1\n"));
  const auto b = readRunOutcomes(write("y.csv", "episode,id,success\n0,y,1\n"));
  EXPECT_THROW(pairRuns(a, b), InputError);
}
