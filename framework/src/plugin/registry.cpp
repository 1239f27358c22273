#include "fewgrasp/plugin/registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <sstream>

#include <spdlog/spdlog.h>

namespace fs = std::filesystem;

namespace fewgrasp::plugin {

/// An open dlopen handle, closed when the last registry entry and instance let go of it.
class LoadedLibrary {
 public:
  LoadedLibrary(void* handle, fs::path file) : handle_(handle), file_(std::move(file)) {}
  ~LoadedLibrary() { dlclose(handle_); }
  LoadedLibrary(const LoadedLibrary&) = delete;
  LoadedLibrary& operator=(const LoadedLibrary&) = delete;
  void* symbol(const char* name) const { return dlsym(handle_, name); }

 private:
  void* handle_;
  fs::path file_;
};

namespace {

/// Folder of the libfewgrasp.so this code is part of: the build tree's lib/ or the install
/// prefix's lib/, so the plugins found are the ones built or installed beside it.
fs::path ownLibraryFolder() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&ownLibraryFolder), &info) && info.dli_fname)
    return fs::absolute(info.dli_fname).parent_path();
  return {};
}

std::string joinPaths(const std::vector<fs::path>& paths) {
  std::string out;
  for (const auto& p : paths) out += (out.empty() ? "" : ":") + p.string();
  return out.empty() ? "(empty)" : out;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "(none)" : out;
}

}  // namespace

std::vector<fs::path> Registry::defaultSearchPath() {
  std::vector<fs::path> path;
  const fs::path own = ownLibraryFolder();
  if (!own.empty()) path.push_back(own / "fewgrasp" / "plugins");
  if (const char* env = std::getenv("FEWGRASP_PLUGIN_PATH")) {
    std::stringstream s(env);
    std::string item;
    while (std::getline(s, item, ':'))
      if (!item.empty()) path.emplace_back(item);
  }
  return path;
}

Registry::Registry(std::vector<fs::path> search_path) : search_path_(std::move(search_path)) {
  std::set<fs::path> seen;
  for (const fs::path& dir : search_path_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      spdlog::debug("plugin search: {} is not a folder, skipped", dir.string());
      continue;
    }
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (e.is_regular_file() && name.rfind("lib", 0) == 0 && e.path().extension() == ".so")
        files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      const fs::path canonical = fs::weakly_canonical(f);
      if (seen.insert(canonical).second) loadLibrary(canonical);
    }
  }
}

void Registry::loadLibrary(const fs::path& file) {
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* err = dlerror();
    throw PluginError(file.string() + ": cannot load plugin library: " + (err ? err : "unknown dlopen error"));
  }
  auto lib = std::make_shared<LoadedLibrary>(handle, file);
  dlerror();
  auto entry = reinterpret_cast<EntryFunction>(lib->symbol(kEntrySymbol));
  if (!entry) {
    const char* err = dlerror();
    throw PluginError(file.string() + ": not a fewgrasp plugin: it does not export '" +
                      kEntrySymbol + "' (" + (err ? err : "symbol is null") + ")");
  }
  const PluginDescriptor* d = entry();
  if (!d) throw PluginError(file.string() + ": plugin entry returned no descriptor");
  if (d->api_version != kPluginApiVersion) {
    throw PluginError(file.string() + ": plugin API version " + std::to_string(d->api_version) +
                      ", but this fewgrasp expects version " + std::to_string(kPluginApiVersion) +
                      "; rebuild the plugin against this fewgrasp");
  }
  if (d->sizeof_descriptor != sizeof(PluginDescriptor) || d->sizeof_registration != sizeof(Registration) ||
      d->sizeof_param_spec != sizeof(ParamSpec)) {
    throw PluginError(file.string() + ": plugin was built with fewgrasp headers whose types differ in "
                      "size from this fewgrasp's (Registration " + std::to_string(d->sizeof_registration) +
                      " vs " + std::to_string(sizeof(Registration)) + " bytes); rebuild the plugin");
  }
  for (const Registration& r : d->registrations->items) {
    const auto key = std::make_pair(r.kind, r.name);
    if (auto it = entries_.find(key); it != entries_.end()) {
      throw PluginError(toString(r.kind) + " plugin '" + r.name + "' is registered twice: by " +
                        it->second.library.string() + " and by " + file.string());
    }
    PluginEntry e{lib, r, file};
    entries_.emplace(key, std::move(e));
    spdlog::debug("plugin {} '{}' {} from {}", toString(r.kind), r.name, r.version, file.string());
  }
}

std::vector<const PluginEntry*> Registry::entries() const {
  std::vector<const PluginEntry*> out;
  for (const auto& [k, e] : entries_) out.push_back(&e);
  return out;
}

std::vector<std::string> Registry::names(PluginKind kind) const {
  std::vector<std::string> out;
  for (const auto& [k, e] : entries_)
    if (k.first == kind) out.push_back(k.second);
  return out;
}

const PluginEntry& Registry::find(PluginKind kind, const std::string& name) const {
  if (auto it = entries_.find({kind, name}); it != entries_.end()) return it->second;
  throw PluginError("no " + toString(kind) + " plugin named '" + name + "'; available " +
                    toString(kind) + " plugins: " + joinNames(names(kind)) +
                    " (plugin search path: " + joinPaths(search_path_) + ")");
}

const PluginEntry& Registry::findAnyKind(const std::string& name) const {
  const PluginEntry* found = nullptr;
  std::vector<std::string> all;
  for (const auto& [k, e] : entries_) {
    all.push_back(toString(k.first) + "/" + k.second);
    if (k.second == name) {
      if (found) throw PluginError("plugin name '" + name + "' is used by several kinds; say which, e.g. " +
                                   toString(found->registration.kind) + "/" + name);
      found = &e;
    }
  }
  if (!found) throw PluginError("no plugin named '" + name + "'; available: " + joinNames(all) +
                                " (plugin search path: " + joinPaths(search_path_) + ")");
  return *found;
}

std::shared_ptr<PluginBase> Registry::instantiate(const PluginEntry& e, const Params& params) const {
  // The holder destroys the instance before it lets go of the library that holds its code.
  struct Holder {
    std::shared_ptr<LoadedLibrary> library;
    std::unique_ptr<PluginBase> instance;
    ~Holder() { instance.reset(); }
  };
  auto holder = std::make_shared<Holder>();
  holder->library = e.handle;
  holder->instance = e.registration.factory(params);
  if (!holder->instance)
    throw PluginError(toString(e.registration.kind) + " plugin '" + e.registration.name + "' from " +
                      e.library.string() + " returned no instance");
  return std::shared_ptr<PluginBase>(holder, holder->instance.get());
}

std::string Registry::mismatchMessage(const PluginEntry& e) {
  return toString(e.registration.kind) + " plugin '" + e.registration.name + "' from " +
         e.library.string() + " does not implement the " + toString(e.registration.kind) +
         " interface of this fewgrasp; rebuild it against this fewgrasp";
}

}  // namespace fewgrasp::plugin
