// Table I layout: counts like 57/60 in Markdown and CSV.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/evaluation/table.h"

using namespace fewgrasp::evaluation;
using ::testing::HasSubstr;

TEST(SuccessTable, CountsPrintAsPercentageWithFraction) {
  Count c;
  for (int i = 0; i < 60; ++i) c.add(i < 57);
  EXPECT_EQ(c.toString(), "95.0% (57/60)");
  EXPECT_EQ(Count{}.toString(), "–");
}

TEST(SuccessTable, MarkdownHasTableIColumnsAndRowsInInsertionOrder) {
  SuccessTable t;
  t.at("IGML-P", "5-shot", "TS1 N") = {57, 60};
  t.at("IGML-P", "1-shot", "TS2 D") = {42, 60};
  const std::string md = t.toMarkdown();
  EXPECT_THAT(md, HasSubstr("| Method | Shots | TS1 N | TS1 C | TS1 D | TS2 N | TS2 C | TS2 D | Noise | Trained |"));
  EXPECT_THAT(md, HasSubstr("| IGML-P | 5-shot | 95.0% (57/60) | – |"));
  EXPECT_LT(md.find("5-shot"), md.find("1-shot"));
  EXPECT_EQ(t.toCsv(),
            "method,shots,column,successes,trials,rate\n"
            "IGML-P,5-shot,TS1 N,57,60,0.9500\n"
            "IGML-P,1-shot,TS2 D,42,60,0.7000\n");
}

TEST(SuccessTable, UnknownColumnIsMisuse) {
  SuccessTable t;
  EXPECT_THROW(t.at("m", "1-shot", "TS3 N"), fewgrasp::UsageError);
}

TEST(SuccessTable, CsvQuotesAMethodNameWithAComma) {
  SuccessTable t;
  t.at("IGML-P, 5 steps", "5-shot", "TS1 N") = {3, 4};
  EXPECT_EQ(t.toCsv(),
            "method,shots,column,successes,trials,rate\n"
            "\"IGML-P, 5 steps\",5-shot,TS1 N,3,4,0.7500\n");
}
