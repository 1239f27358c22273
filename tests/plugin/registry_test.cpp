#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>

#include "fewgrasp/decoder/decoder.h"
#include "fewgrasp/plugin/registry.h"
#include "fewgrasp/policy/policy.h"

namespace fs = std::filesystem;
using namespace fewgrasp;
using namespace fewgrasp::plugin;
using ::testing::AllOf;
using ::testing::HasSubstr;

namespace {
const fs::path kFixtures = FEWGRASP_FIXTURE_DIR;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const PluginError& e) {
    return e.what();
  }
  return "(no PluginError thrown)";
}
}  // namespace

TEST(Registry, FindsEveryPluginOfAFolderWithKindVersionAndLibrary) {
  Registry r({kFixtures / "good"});
  EXPECT_EQ(r.entries().size(), 4u);
  const PluginEntry& e = r.find(PluginKind::Policy, "test_colour");
  EXPECT_EQ(e.registration.version, "0.1.0");
  EXPECT_EQ(e.library.filename(), "libfixture_colour_world.so");
  EXPECT_EQ(r.names(PluginKind::Decoder), std::vector<std::string>{"test_argmax"});
}

TEST(Registry, UnknownNameListsKindSearchPathAndExistingNames) {
  Registry r({kFixtures / "good", "/no/such/folder"});
  const std::string msg = errorOf([&] { r.find(PluginKind::Policy, "igml_q"); });
  EXPECT_THAT(msg, AllOf(HasSubstr("no policy plugin named 'igml_q'"), HasSubstr("test_colour"),
                         HasSubstr((kFixtures / "good").string()), HasSubstr("/no/such/folder")));
}

TEST(Registry, LibraryWithoutEntryIsRefusedNamingFileAndSymbol) {
  const std::string msg = errorOf([] { Registry r({kFixtures / "no_entry"}); });
  EXPECT_THAT(msg, AllOf(HasSubstr("libfixture_no_entry.so"), HasSubstr("fewgrasp_plugin_descriptor"),
                         HasSubstr("not a fewgrasp plugin")));
}

TEST(Registry, WrongApiVersionIsRefused) {
  const std::string msg = errorOf([] { Registry r({kFixtures / "wrong_version"}); });
  EXPECT_THAT(msg, AllOf(HasSubstr("libfixture_wrong_version.so"), HasSubstr("API version 42"),
                         HasSubstr("expects version 1")));
}

TEST(Registry, DlopenFailureCarriesDlerror) {
  const std::string msg = errorOf([] { Registry r({kFixtures / "unresolved"}); });
  EXPECT_THAT(msg, AllOf(HasSubstr("libfixture_unresolved.so"), HasSubstr("cannot load plugin library"),
                         HasSubstr("fewgrasp_fixture_symbol_that_does_not_exist")));
}

TEST(Registry, TwoLibrariesRegisteringOneNameIsAnErrorNamingBoth) {
  const std::string msg = errorOf([] { Registry r({kFixtures / "good", kFixtures / "duplicate"}); });
  EXPECT_THAT(msg, AllOf(HasSubstr("decoder plugin 'test_argmax' is registered twice"),
                         HasSubstr("libfixture_colour_world.so"), HasSubstr("libfixture_duplicate.so")));
}

TEST(Registry, SameFolderTwiceLoadsOnce) {
  Registry r({kFixtures / "good", kFixtures / "good"});
  EXPECT_EQ(r.entries().size(), 4u);
}

TEST(Registry, InstanceOutlivesRegistryAndKeepsLibraryLoaded) {
  std::shared_ptr<Policy> policy;
  {
    Registry r({kFixtures / "good"});
    policy = r.create<Policy>("test_colour", Params::defaults(r.find(PluginKind::Policy, "test_colour").registration.params));
  }
  // The registry is gone; calling into the instance runs code of the plugin library, which
  // would crash had the library been closed.
  EXPECT_EQ(policy->info().branches, 1);
  policy.reset();
}

TEST(Registry, WrongInterfaceForKindIsCaughtByCreate) {
  Registry r({kFixtures / "good"});
  // The kind selects the entry, so asking for a decoder by a policy's name is "not found".
  EXPECT_THROW(r.create<Decoder>("test_colour", Params()), PluginError);
}

TEST(Registry, DefaultSearchPathAppendsEnvironmentFolders) {
  setenv("FEWGRASP_PLUGIN_PATH", "/a/b::/c", 1);
  const auto path = Registry::defaultSearchPath();
  unsetenv("FEWGRASP_PLUGIN_PATH");
  ASSERT_GE(path.size(), 3u);
  EXPECT_EQ(path[path.size() - 2], fs::path("/a/b"));
  EXPECT_EQ(path.back(), fs::path("/c"));
  // First comes the plugin folder beside libfewgrasp (the build tree here).
  EXPECT_EQ(path.front().filename(), "plugins");
}

TEST(Registry, FindAnyKindByName) {
  Registry r({kFixtures / "good"});
  EXPECT_EQ(r.findAnyKind("test_locate").registration.kind, PluginKind::Executor);
  EXPECT_THAT(errorOf([&] { r.findAnyKind("nope"); }), HasSubstr("executor/test_locate"));
}
