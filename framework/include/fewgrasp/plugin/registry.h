#pragma once
/// @file Finding, loading and instantiating plugins.
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "fewgrasp/core/error.h"
#include "fewgrasp/plugin/plugin_api.h"

namespace fewgrasp::plugin {

/// A plugin problem: unknown name, refused library, duplicate registration.
class PluginError : public Exception {
 public:
  using Exception::Exception;
};

class LoadedLibrary;

/// A library on the search path that the scan skipped, and why.
struct BrokenLibrary {
  std::filesystem::path library;
  std::string reason;  ///< one line: the PluginError's message, naming the library and the cause
};

/// A registered plugin and the library it came from.
struct PluginEntry {
  /// Keeps the library open; declared first so that it is destroyed last, after the
  /// registration whose factory code lives in that library.
  std::shared_ptr<LoadedLibrary> handle;
  Registration registration;
  std::filesystem::path library;
};

/// Loads plugin libraries and creates instances by kind and name.
///
/// Search order: the build tree's plugin folder, the install prefix's plugin folder, then
/// each folder of FEWGRASP_PLUGIN_PATH (colon separated). Every lib*.so found is loaded
/// with dlopen(RTLD_NOW | RTLD_LOCAL). Instances hold a reference to their library, so a
/// library is never closed while an instance lives, even after the registry is gone.
///
/// One bad library must not stop every command: the scan skips a library it cannot use (with
/// a warning, listed in broken()), and a name that two libraries register is withdrawn (listed
/// in broken() too). Only asking for a plugin that is missing or withdrawn fails, and that
/// error names the broken libraries, since the plugin asked for may be in one of them.
class Registry {
 public:
  /// Scans `search_path` (in order). A library that cannot be used, or that registers a name
  /// another library already registered, is recorded in broken() rather than thrown. An empty
  /// path is fine (no plugins).
  explicit Registry(std::vector<std::filesystem::path> search_path);
  /// The default search path as described above.
  static std::vector<std::filesystem::path> defaultSearchPath();
  /// A registry over the default search path.
  static Registry fromDefaultPath() { return Registry(defaultSearchPath()); }

  /// Loads one library file explicitly; throws PluginError naming the file and the cause if
  /// it cannot be used or registers a name that is taken (and then registers nothing).
  void loadLibrary(const std::filesystem::path& file);
  /// Libraries the scan skipped and names withdrawn because two libraries register them.
  const std::vector<BrokenLibrary>& broken() const { return broken_; }

  const std::vector<std::filesystem::path>& searchPath() const { return search_path_; }
  /// All plugins, ordered by kind then name.
  std::vector<const PluginEntry*> entries() const;
  /// Throws PluginError naming the kind, the search path and the existing names.
  const PluginEntry& find(PluginKind kind, const std::string& name) const;
  /// Finds by name alone (any kind); throws PluginError listing every plugin if unknown.
  const PluginEntry& findAnyKind(const std::string& name) const;
  /// Names registered for a kind, sorted.
  std::vector<std::string> names(PluginKind kind) const;

  /// Creates an instance; the library stays loaded as long as the returned pointer lives.
  template <typename Interface>
  std::shared_ptr<Interface> create(const std::string& name, const Params& params) const {
    const PluginEntry& e = find(KindOf<Interface>::value, name);
    std::shared_ptr<PluginBase> base = instantiate(e, params);
    auto* typed = dynamic_cast<Interface*>(base.get());
    if (!typed) throw PluginError(mismatchMessage(e));
    return std::shared_ptr<Interface>(base, typed);
  }

  /// Creates an instance without knowing its interface type. An exception from the plugin's
  /// constructor that is a fewgrasp::Exception (bad input, misuse) passes through unchanged;
  /// any other (a std::exception or a foreign one) becomes a PluginError naming the plugin,
  /// its library and the exception.
  std::shared_ptr<PluginBase> instantiate(const PluginEntry& entry, const Params& params) const;

 private:
  using Key = std::pair<PluginKind, std::string>;
  static std::string mismatchMessage(const PluginEntry& e);
  /// Registers every plugin of an opened library, or none: throws PluginError if the library
  /// (refuse_taken) or another one already registers a name; without refuse_taken a taken
  /// name is withdrawn from both and recorded in broken_.
  void addLibrary(const std::filesystem::path& file, bool refuse_taken);
  std::string brokenSummary() const;
  std::vector<std::filesystem::path> search_path_;
  std::map<Key, PluginEntry> entries_;
  std::map<Key, std::string> withdrawn_;  ///< names two libraries register -> why
  std::vector<BrokenLibrary> broken_;
};

}  // namespace fewgrasp::plugin
