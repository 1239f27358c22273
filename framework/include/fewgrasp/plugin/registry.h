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
class Registry {
 public:
  /// Scans `search_path` (in order); throws PluginError for a refused library or a name
  /// registered twice. An empty path is fine (no plugins).
  explicit Registry(std::vector<std::filesystem::path> search_path);
  /// The default search path as described above.
  static std::vector<std::filesystem::path> defaultSearchPath();
  /// A registry over the default search path.
  static Registry fromDefaultPath() { return Registry(defaultSearchPath()); }

  /// Loads one library file explicitly (also used by the scan).
  void loadLibrary(const std::filesystem::path& file);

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

  /// Creates an instance without knowing its interface type.
  std::shared_ptr<PluginBase> instantiate(const PluginEntry& entry, const Params& params) const;

 private:
  static std::string mismatchMessage(const PluginEntry& e);
  std::vector<std::filesystem::path> search_path_;
  std::map<std::pair<PluginKind, std::string>, PluginEntry> entries_;
};

}  // namespace fewgrasp::plugin
