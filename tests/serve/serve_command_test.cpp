// Specifies `fewgrasp serve`'s command line: its help, and refusals before anything listens.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include "../cli/cli_runner.h"
#include "serve_fixture.h"

using ::testing::HasSubstr;
using fewgrasp::test::runCli;

TEST(ServeCommand, HelpNamesTheFoldersAndTheLoopbackDefault) {
  const auto r = runCli("serve --help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* option : {"--data", "--out", "--host", "--port", "--policies", "--max-body"}) EXPECT_THAT(r.output, HasSubstr(option));
  EXPECT_THAT(r.output, HasSubstr("127.0.0.1"));
}

TEST(ServeCommand, AMissingDataFolderIsRefusedBeforeListening) {
  const auto out = fewgrasp::serve_test::freshFolder("cli_missing_data");
  const auto r = runCli("serve --port 0 --data /nonexistent/recordings --out " + out.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("/nonexistent/recordings"));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("http://")));
}

TEST(ServeCommand, MissingPagesAreNamed) {
  const auto out = fewgrasp::serve_test::freshFolder("cli_no_pages");
  const auto r = runCli("serve --port 0 --out " + out.string() + " --web " + out.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("web pages not found: " + (out / "index.html").string()));
}
