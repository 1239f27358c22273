#include <gtest/gtest.h>

#include <filesystem>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"

namespace fs = std::filesystem;
using namespace fewgrasp;

TEST(AtomicFile, FailedWriteLeavesOldFileAndNoTemporary) {
  const fs::path dir = fs::temp_directory_path() / "fewgrasp_atomic_test";
  fs::remove_all(dir);
  writeTextAtomically(dir / "a.txt", "old");
  EXPECT_THROW(writeFileAtomically(dir / "a.txt", [](const fs::path& tmp) {
                 writeTextAtomically(tmp, "half");  // something was written...
                 throw Exception("disk full");       // ...then the writer failed
               }),
               Exception);
  EXPECT_EQ(readTextFile(dir / "a.txt"), "old");
  int files = 0;
  for (auto& e : fs::directory_iterator(dir)) { (void)e; ++files; }
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

TEST(AtomicFile, MissingFileNamesThePath) {
  try {
    readTextFile("/nonexistent/x.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.yaml"), std::string::npos);
  }
}
