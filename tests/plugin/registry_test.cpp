#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>

#include "fewgrasp/core/error.h"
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

namespace {
// The library file of a one-library fixture folder.
fs::path fixtureLibrary(const std::string& folder) {
  for (const auto& e : fs::directory_iterator(kFixtures / folder))
    if (e.path().extension() == ".so") return e.path();
  return kFixtures / folder / "(no library)";
}
// Loads that library explicitly into an empty registry.
void loadAlone(const std::string& folder) { Registry(std::vector<fs::path>{}).loadLibrary(fixtureLibrary(folder)); }
}  // namespace

TEST(Registry, LibraryWithoutEntryIsRefusedNamingFileAndSymbol) {
  const std::string msg = errorOf([] { loadAlone("no_entry"); });
  EXPECT_THAT(msg, AllOf(HasSubstr("libfixture_no_entry.so"), HasSubstr("fewgrasp_plugin_descriptor"),
                         HasSubstr("not a fewgrasp plugin")));
}

TEST(Registry, WrongApiVersionIsRefused) {
  const std::string msg = errorOf([] { loadAlone("wrong_version"); });
  EXPECT_THAT(msg, AllOf(HasSubstr("libfixture_wrong_version.so"), HasSubstr("API version 42"),
                         HasSubstr("expects version 1")));
}

TEST(Registry, DlopenFailureCarriesDlerror) {
  const std::string msg = errorOf([] { loadAlone("unresolved"); });
  EXPECT_THAT(msg, AllOf(HasSubstr("libfixture_unresolved.so"), HasSubstr("cannot load plugin library"),
                         HasSubstr("fewgrasp_fixture_symbol_that_does_not_exist")));
}

// Each of these once crashed the program (segfault, abort) or lost the library's name.
TEST(Registry, EntrySymbolThatIsDataIsRefusedNotCalled) {
  EXPECT_THAT(errorOf([] { loadAlone("data_symbol"); }),
              AllOf(HasSubstr("libfixture_data_symbol.so"), HasSubstr("is a data symbol, not a function")));
}

TEST(Registry, EntrySymbolWithNullAddressIsRefused) {
  EXPECT_THAT(errorOf([] { loadAlone("null_symbol"); }),
              AllOf(HasSubstr("libfixture_null_symbol.so"), HasSubstr("with a null address")));
}

TEST(Registry, DescriptorWithNullRegistrationsIsRefused) {
  EXPECT_THAT(errorOf([] { loadAlone("null_registrations"); }),
              AllOf(HasSubstr("libfixture_null_registrations.so"), HasSubstr("no registration list")));
}

TEST(Registry, EntryThatThrowsIsAPluginErrorNamingTheLibraryAndTheCause) {
  EXPECT_THAT(errorOf([] { loadAlone("entry_throws"); }),
              AllOf(HasSubstr("libfixture_entry_throws.so"), HasSubstr("entry function threw: licence file not found")));
  EXPECT_THAT(errorOf([] { loadAlone("entry_throws_foreign"); }),
              AllOf(HasSubstr("libfixture_entry_throws_foreign.so"),
                    HasSubstr("threw an exception of type fixture::RegistrationFailed, which is not a std::exception")));
}

TEST(Registry, ConstructorExceptionsAreCaughtAndNameThePluginAndLibrary) {
  Registry r({kFixtures / "constructor_throws"});
  ASSERT_TRUE(r.broken().empty());
  EXPECT_THAT(errorOf([&] { r.create<Decoder>("test_throws_foreign", Params()); }),
              AllOf(HasSubstr("decoder plugin 'test_throws_foreign'"), HasSubstr("libfixture_constructor_throws.so"),
                    HasSubstr("constructor threw an exception of type"), HasSubstr("NotAStdException")));
  EXPECT_THAT(errorOf([&] { r.create<Decoder>("test_throws_std", Params()); }),
              AllOf(HasSubstr("decoder plugin 'test_throws_std'"), HasSubstr("libfixture_constructor_throws.so"),
                    HasSubstr("constructor failed: vector::_M_range_check")));
  // Bad input keeps its type and its message.
  EXPECT_THROW(r.create<Decoder>("test_throws_input", Params()), InputError);
}

TEST(Registry, ScanSkipsBrokenLibrariesAndKeepsTheGoodOnes) {
  std::vector<fs::path> path = {kFixtures / "good"};
  for (const char* bad : {"no_entry", "wrong_version", "unresolved", "data_symbol", "null_symbol", "null_registrations",
                          "entry_throws", "entry_throws_foreign"})
    path.push_back(kFixtures / bad);
  Registry r(path);
  EXPECT_EQ(r.entries().size(), 4u);
  ASSERT_EQ(r.broken().size(), 8u);
  EXPECT_EQ(r.broken()[0].library.filename(), "libfixture_no_entry.so");
  EXPECT_THAT(r.broken()[0].reason, HasSubstr("not a fewgrasp plugin"));
  // Only asking for a plugin that is not there fails, and the message names what was skipped.
  EXPECT_NO_THROW(r.find(PluginKind::Policy, "test_colour"));
  EXPECT_THAT(errorOf([&] { r.find(PluginKind::Policy, "from_a_broken_library"); }),
              AllOf(HasSubstr("8 plugin libraries were skipped"), HasSubstr("libfixture_entry_throws.so")));
}

TEST(Registry, TwoLibrariesRegisteringOneNameWithdrawTheNameNamingBoth) {
  Registry r({kFixtures / "good", kFixtures / "duplicate"});
  // The scan goes on: the other plugins of both libraries stay usable.
  EXPECT_EQ(r.entries().size(), 3u);
  ASSERT_EQ(r.broken().size(), 1u);
  const std::string msg = errorOf([&] { r.find(PluginKind::Decoder, "test_argmax"); });
  EXPECT_THAT(msg, AllOf(HasSubstr("decoder plugin 'test_argmax' is registered twice"),
                         HasSubstr("libfixture_colour_world.so"), HasSubstr("libfixture_duplicate.so")));
  // Loaded explicitly, a library with a taken name is refused whole.
  Registry explicit_load({kFixtures / "good"});
  EXPECT_THAT(errorOf([&] { explicit_load.loadLibrary(fixtureLibrary("duplicate")); }), HasSubstr("registered twice"));
  EXPECT_EQ(explicit_load.entries().size(), 4u);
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
