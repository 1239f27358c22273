#include "fewgrasp/plugin/registry.h"

#include <cxxabi.h>
#include <dlfcn.h>
#include <link.h>

#include <algorithm>
#include <cstdlib>
#include <typeinfo>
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

/// The type of the exception being handled, demangled ("int", "my::Oops"), for messages
/// about exceptions that are not std::exception.
std::string currentExceptionType() {
  const std::type_info* t = abi::__cxa_current_exception_type();
  if (!t) return "an unknown type";
  int status = 0;
  char* name = abi::__cxa_demangle(t->name(), nullptr, nullptr, &status);
  std::string out = status == 0 && name ? name : t->name();
  std::free(name);
  return out;
}

/// Whether the symbol at `address` is a function (or an indirect function), as its ELF symbol
/// table entry says: calling a data symbol would jump into data.
bool isFunctionSymbol(void* address) {
  Dl_info info{};
  void* entry = nullptr;  // the symbol's ElfW(Sym)
  if (!dladdr1(address, &info, &entry, RTLD_DL_SYMENT) || !entry) return true;  // unknown: trust it
  const auto* sym = static_cast<const ElfW(Sym)*>(entry);
  const int type = ELF64_ST_TYPE(sym->st_info);
  return type == STT_FUNC || type == STT_GNU_IFUNC;
}

/// Opens `file` and checks what it exports and returns; throws PluginError naming the file and
/// the cause. The registrations are copied, so nothing the library returned is read later.
std::vector<Registration> readLibrary(const fs::path& file, std::shared_ptr<LoadedLibrary>& lib) {
  const std::string where = file.string() + ": ";
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* err = dlerror();
    throw PluginError(where + "cannot load plugin library: " + (err ? err : "unknown dlopen error"));
  }
  lib = std::make_shared<LoadedLibrary>(handle, file);
  dlerror();
  void* symbol = lib->symbol(kEntrySymbol);
  if (const char* err = dlerror())
    throw PluginError(where + "not a fewgrasp plugin: it does not export '" + kEntrySymbol + "' (" + err + ")");
  if (!symbol)
    throw PluginError(where + "not a fewgrasp plugin: it exports '" + kEntrySymbol + "' with a null address");
  if (!isFunctionSymbol(symbol))
    throw PluginError(where + "not a fewgrasp plugin: '" + kEntrySymbol +
                      "' is a data symbol, not a function (use FEWGRASP_PLUGIN_ENTRY)");
  const auto entry = reinterpret_cast<EntryFunction>(symbol);
  const PluginDescriptor* d = nullptr;
  try {
    d = entry();
  } catch (const std::exception& e) {
    throw PluginError(where + "the plugin entry function threw: " + e.what());
  } catch (...) {
    throw PluginError(where + "the plugin entry function threw an exception of type " + currentExceptionType() +
                      ", which is not a std::exception");
  }
  if (!d) throw PluginError(where + "plugin entry returned no descriptor");
  if (d->api_version != kPluginApiVersion) {
    throw PluginError(where + "plugin API version " + std::to_string(d->api_version) +
                      ", but this fewgrasp expects version " + std::to_string(kPluginApiVersion) +
                      "; rebuild the plugin against this fewgrasp");
  }
  if (d->sizeof_descriptor != sizeof(PluginDescriptor) || d->sizeof_registration != sizeof(Registration) ||
      d->sizeof_param_spec != sizeof(ParamSpec)) {
    throw PluginError(where + "plugin was built with fewgrasp headers whose types differ in "
                      "size from this fewgrasp's (Registration " + std::to_string(d->sizeof_registration) +
                      " vs " + std::to_string(sizeof(Registration)) + " bytes); rebuild the plugin");
  }
  if (!d->registrations) throw PluginError(where + "plugin descriptor has no registration list (null pointer)");
  std::vector<Registration> out = d->registrations->items;
  std::set<std::pair<PluginKind, std::string>> own;
  for (const Registration& r : out) {
    PluginKind kind;
    if (!parseKind(toString(r.kind), kind))
      throw PluginError(where + "plugin '" + r.name + "' has an unknown kind (" + std::to_string(int(r.kind)) + ")");
    if (r.name.empty()) throw PluginError(where + "a " + toString(r.kind) + " plugin has an empty name");
    if (!r.factory) throw PluginError(where + toString(r.kind) + " plugin '" + r.name + "' has no factory");
    if (!own.insert({r.kind, r.name}).second)
      throw PluginError(where + toString(r.kind) + " plugin '" + r.name + "' is registered twice by this library");
  }
  return out;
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
      if (!seen.insert(canonical).second) continue;
      try {
        addLibrary(canonical, false);
      } catch (const PluginError& e) {
        spdlog::warn("plugin library skipped: {}", e.what());
        broken_.push_back({canonical, e.what()});
      }
    }
  }
}

void Registry::loadLibrary(const fs::path& file) { addLibrary(file, true); }

void Registry::addLibrary(const fs::path& file, bool refuse_taken) {
  std::shared_ptr<LoadedLibrary> lib;
  const std::vector<Registration> regs = readLibrary(file, lib);
  if (refuse_taken) {
    for (const Registration& r : regs) {
      const Key key{r.kind, r.name};
      if (auto it = entries_.find(key); it != entries_.end())
        throw PluginError(toString(r.kind) + " plugin '" + r.name + "' is registered twice: by " +
                          it->second.library.string() + " and by " + file.string());
      if (auto it = withdrawn_.find(key); it != withdrawn_.end()) throw PluginError(it->second);
    }
  }
  for (const Registration& r : regs) {
    const Key key{r.kind, r.name};
    if (auto it = withdrawn_.find(key); it != withdrawn_.end()) {
      it->second += " and by " + file.string();
      broken_.push_back({file, it->second});
      continue;
    }
    if (auto it = entries_.find(key); it != entries_.end()) {
      // Neither library's plugin is used: picking the first found would depend on the search
      // order, and a pipeline could silently run the wrong code.
      const std::string why = toString(r.kind) + " plugin '" + r.name + "' is registered twice: by " +
                              it->second.library.string() + " and by " + file.string();
      spdlog::warn("plugin withdrawn: {}", why);
      withdrawn_.emplace(key, why);
      broken_.push_back({file, why});
      entries_.erase(it);
      continue;
    }
    entries_.emplace(key, PluginEntry{lib, r, file});
    spdlog::debug("plugin {} '{}' {} from {}", toString(r.kind), r.name, r.version, file.string());
  }
}

std::string Registry::brokenSummary() const {
  if (broken_.empty()) return "";
  std::string out = "; " + std::to_string(broken_.size()) + " plugin librar" + (broken_.size() == 1 ? "y was" : "ies were") +
                    " skipped: ";
  for (std::size_t i = 0; i < broken_.size(); ++i) out += (i ? "; " : "") + broken_[i].reason;
  return out;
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
  if (auto it = withdrawn_.find({kind, name}); it != withdrawn_.end())
    throw PluginError(it->second + "; rename one, or remove one library from the plugin search path");
  throw PluginError("no " + toString(kind) + " plugin named '" + name + "'; available " +
                    toString(kind) + " plugins: " + joinNames(names(kind)) +
                    " (plugin search path: " + joinPaths(search_path_) + ")" + brokenSummary());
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
  for (const auto& [k, why] : withdrawn_)
    if (!found && k.second == name) throw PluginError(why);
  if (!found) throw PluginError("no plugin named '" + name + "'; available: " + joinNames(all) +
                                " (plugin search path: " + joinPaths(search_path_) + ")" + brokenSummary());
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
  const std::string plugin = toString(e.registration.kind) + " plugin '" + e.registration.name + "' from " +
                             e.library.string();
  try {
    holder->instance = e.registration.factory(params);
  } catch (const Exception&) {
    throw;  // bad input or misuse, already worded for a person (a missing checkpoint, ...)
  } catch (const std::exception& ex) {
    throw PluginError(plugin + ": its constructor failed: " + ex.what());
  } catch (...) {
    throw PluginError(plugin + ": its constructor threw an exception of type " + currentExceptionType() +
                      ", which is not a std::exception");
  }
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
