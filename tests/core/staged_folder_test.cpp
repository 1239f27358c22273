// A run's output folder: staged beside its place, renamed into place when complete; an earlier
// run's output is kept as .previous; anything else at the place is never touched.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include <sys/wait.h>
#include <unistd.h>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/core/staged_folder.h"

namespace fs = std::filesystem;
using namespace fewgrasp;
using ::testing::HasSubstr;

namespace {
fs::path freshRoot(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("fewgrasp_staged_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
int entries(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) { (void)e; ++n; }
  return n;
}
}  // namespace

TEST(StagedFolder, WritesBesideThePlaceAndRenamesIntoPlaceOnCommit) {
  const fs::path root = freshRoot("commit");
  StagedFolder f(root / "out", StagedFolder::Replace::EarlierRun);
  EXPECT_EQ(f.path().parent_path(), root);
  EXPECT_THAT(f.path().filename().string(), HasSubstr(".out.partial-"));
  writeTextAtomically(f.path() / "report.md", "new");
  EXPECT_FALSE(fs::exists(root / "out"));
  f.commit();
  EXPECT_EQ(readTextFile(root / "out" / "report.md"), "new");
  EXPECT_TRUE(fs::exists(root / "out" / StagedFolder::kMarker));
  EXPECT_EQ(entries(root), 1);
}

// A killed run: nothing renamed; the earlier report is as it was, and its figures too.
TEST(StagedFolder, AnUnfinishedRunLeavesTheEarlierOutputUntouched) {
  const fs::path root = freshRoot("killed");
  {
    StagedFolder first(root / "out", StagedFolder::Replace::EarlierRun);
    writeTextAtomically(first.path() / "report.md", "old report");
    writeTextAtomically(first.path() / "figures" / "a.png", "old figure");
    first.commit();
  }
  // The killed run: a child process stages, writes and ends without commit or clean-up (no
  // destructor runs). A child rather than a leaked object, so LeakSanitizer has nothing to report.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    StagedFolder killed(root / "out", StagedFolder::Replace::EarlierRun);
    writeTextAtomically(killed.path() / "report.md", "half");
    std::_Exit(0);
  }
  int child_status = 0;
  ASSERT_EQ(::waitpid(child, &child_status, 0), child);
  ASSERT_TRUE(WIFEXITED(child_status) && WEXITSTATUS(child_status) == 0) << "the child failed to stage its run";
  fs::path staging;
  for (const auto& e : fs::directory_iterator(root))
    if (e.path().filename() != "out") staging = e.path();
  ASSERT_FALSE(staging.empty()) << "the killed run left no staging folder";
  EXPECT_EQ(readTextFile(staging / "report.md"), "half");
  EXPECT_EQ(readTextFile(root / "out" / "report.md"), "old report");
  EXPECT_EQ(readTextFile(root / "out" / "figures" / "a.png"), "old figure");
  EXPECT_TRUE(fs::exists(staging));  // named as unfinished, beside
  fs::remove_all(staging);
  {
    // An exception instead: the staging folder is removed, the output untouched.
    StagedFolder failed(root / "out", StagedFolder::Replace::EarlierRun);
    writeTextAtomically(failed.path() / "report.md", "half");
  }
  EXPECT_EQ(readTextFile(root / "out" / "report.md"), "old report");
  EXPECT_EQ(entries(root), 1);
}

// The leftover of a killed writer is removed by the next writer to the same place, once no
// process has the id in its name; a live writer's folder and look-alike names are left alone.
TEST(StagedFolder, LeftoverOfAKilledWriterIsRemovedByTheNextOneButALiveWritersIsKept) {
  const fs::path root = freshRoot("leftover");
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // gone: its id names no process now
  const fs::path dead = root / (".out.partial-" + std::to_string(child));
  const fs::path live = root / (".out.partial-" + std::to_string(::getppid()));
  const fs::path other = root / ".out.partial-notapid";
  const fs::path other_place = root / (".elsewhere.partial-" + std::to_string(child));
  for (const auto& d : {dead, live, other, other_place}) writeTextAtomically(d / "report.md", "half");
  StagedFolder f(root / "out", StagedFolder::Replace::EarlierRun);
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));
  EXPECT_TRUE(fs::exists(other_place));
  f.commit();
  fs::remove_all(root);
}

TEST(StagedFolder, TheEarlierRunIsKeptAsPreviousAndSaidSo) {
  const fs::path root = freshRoot("previous");
  for (const char* text : {"one", "two", "three"}) {
    StagedFolder f(root / "out", StagedFolder::Replace::EarlierRun);
    writeTextAtomically(f.path() / "report.md", text);
    f.commit();
  }
  EXPECT_EQ(readTextFile(root / "out" / "report.md"), "three");
  EXPECT_EQ(readTextFile(root / "out.previous" / "report.md"), "two");
  EXPECT_EQ(entries(root), 2);
}

TEST(StagedFolder, AFolderThatIsNotARunsOutputIsNeverReplaced) {
  const fs::path root = freshRoot("foreign");
  writeTextAtomically(root / "mine" / "notes.txt", "precious");
  try {
    StagedFolder f(root / "mine", StagedFolder::Replace::EarlierRun);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("not the output of a fewgrasp run"));
  }
  EXPECT_EQ(readTextFile(root / "mine" / "notes.txt"), "precious");
  EXPECT_EQ(entries(root), 1);  // no staging folder left
  // A dataset folder must be new or empty.
  EXPECT_THROW(StagedFolder(root / "mine", StagedFolder::Replace::OnlyEmpty), InputError);
  fs::create_directories(root / "empty");
  StagedFolder e(root / "empty", StagedFolder::Replace::OnlyEmpty);
  e.commit();
  EXPECT_FALSE(fs::exists(root / "empty" / StagedFolder::kMarker));
  EXPECT_THROW(StagedFolder("", StagedFolder::Replace::EarlierRun), InputError);
}
