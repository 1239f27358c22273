// Specifies which paths a browser may name: inside the served folders only, symlinks followed.
#include <gtest/gtest.h>

#include <fstream>

#include "fewgrasp/core/error.h"
#include "fewgrasp/serve/confined_paths.h"
#include "serve_fixture.h"

namespace fs = std::filesystem;
using fewgrasp::InputError;
using fewgrasp::serve::ConfinedPaths;
using namespace fewgrasp::serve_test;

namespace {

struct Folders {
  fs::path data, out, outside;
};

Folders makeFolders(const std::string& name) {
  Folders f{freshFolder(name + "/data"), freshFolder(name + "/out"), freshFolder(name + "/outside")};
  fs::create_directories(f.data / "rec");
  std::ofstream(f.data / "rec" / "a.png") << "x";
  std::ofstream(f.outside / "secret.png") << "x";
  return f;
}

}  // namespace

TEST(ConfinedPaths, APathInsideADataFolderResolves) {
  const Folders f = makeFolders("inside");
  const ConfinedPaths p({f.data}, f.out);
  EXPECT_EQ(p.resolveForReading(0, "rec/a.png"), fs::canonical(f.data / "rec" / "a.png"));
  EXPECT_EQ(p.resolveForReading(0, ""), fs::canonical(f.data));
}

TEST(ConfinedPaths, TheOutputFolderIsTheLastReadRoot) {
  const Folders f = makeFolders("last");
  const ConfinedPaths p({f.data}, f.out);
  ASSERT_EQ(p.readRoots().size(), 2u);
  EXPECT_EQ(p.readRoots().back(), fs::canonical(f.out));
}

TEST(ConfinedPaths, DotDotIsRefusedEvenWhenItWouldStayInside) {
  const Folders f = makeFolders("dotdot");
  const ConfinedPaths p({f.data}, f.out);
  EXPECT_THROW(p.resolveForReading(0, "../outside/secret.png"), InputError);
  EXPECT_THROW(p.resolveForReading(0, "rec/../rec/a.png"), InputError);
  EXPECT_THROW(p.resolveForWriting("../x"), InputError);
}

TEST(ConfinedPaths, AnAbsolutePathIsRefused) {
  const Folders f = makeFolders("absolute");
  const ConfinedPaths p({f.data}, f.out);
  EXPECT_THROW(p.resolveForReading(0, (f.outside / "secret.png").string()), InputError);
  EXPECT_THROW(p.resolveForWriting((f.outside / "new").string()), InputError);
}

TEST(ConfinedPaths, ASymlinkLeadingOutsideIsRefusedWithItsTarget) {
  const Folders f = makeFolders("symlink");
  fs::create_directory_symlink(f.outside, f.data / "escape");
  const ConfinedPaths p({f.data}, f.out);
  try {
    p.resolveForReading(0, "escape/secret.png");
    FAIL() << "a symlink out of the data folder was followed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the served folder"), std::string::npos) << e.what();
  }
}

TEST(ConfinedPaths, WritingThroughASymlinkedFolderInTheOutputIsRefused) {
  const Folders f = makeFolders("write_symlink");
  fs::create_directory_symlink(f.outside, f.out / "link");
  const ConfinedPaths p({f.data}, f.out);
  EXPECT_THROW(p.resolveForWriting("link/new.png"), InputError);
  EXPECT_THROW(p.resolveForWriting("link"), InputError);
  EXPECT_EQ(p.resolveForWriting("fresh/new.png"), fs::canonical(f.out) / "fresh" / "new.png");
}

TEST(ConfinedPaths, AnUnknownRootIndexIsRefused) {
  const Folders f = makeFolders("index");
  const ConfinedPaths p({f.data}, f.out);
  EXPECT_THROW(p.resolveForReading(2, "rec"), InputError);
}

TEST(ConfinedPaths, AMissingDataFolderIsNamed) {
  const Folders f = makeFolders("missing");
  try {
    ConfinedPaths({f.data / "nope"}, f.out);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nope"), std::string::npos) << e.what();
  }
}
