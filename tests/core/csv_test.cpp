// CSV fields: plain text unchanged, commas, quotes and line breaks quoted.
#include <gtest/gtest.h>

#include "fewgrasp/core/csv.h"

using namespace fewgrasp;

TEST(CsvField, PlainTextIsUnchanged) { EXPECT_EQ(csvField("IGML-P"), "IGML-P"); }

TEST(CsvField, CommasQuotesAndLineBreaksAreQuoted) {
  EXPECT_EQ(csvField("IGML-P, 5 steps"), "\"IGML-P, 5 steps\"");
  EXPECT_EQ(csvField("a \"b\""), "\"a \"\"b\"\"\"");
  EXPECT_EQ(csvField("two\nlines"), "\"two\nlines\"");
}

TEST(SplitCsvLine, UndoesCsvFieldAndKeepsEmptyFields) {
  const std::string line = csvField("IGML-P, 5 steps") + "," + csvField("a \"b\"") + ",,x,";
  EXPECT_EQ(splitCsvLine(line), (std::vector<std::string>{"IGML-P, 5 steps", "a \"b\"", "", "x", ""}));
  EXPECT_EQ(splitCsvLine("object,part,x"), (std::vector<std::string>{"object", "part", "x"}));
  EXPECT_EQ(splitCsvLine(""), (std::vector<std::string>{""}));
}
