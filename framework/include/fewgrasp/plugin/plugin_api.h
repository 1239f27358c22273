#pragma once
/// @file What a plugin library exports: one extern "C" entry returning a descriptor.
///
/// A plugin source file ends with
///
///     FEWGRASP_PLUGIN_ENTRY(registerPlugins) {
///       registerPlugins.add<MyExecutor>("my_task", "1.0.0", "One-line description",
///                                       MyExecutor::schema());
///     }
///
/// where MyExecutor derives from a kind interface (fewgrasp::Executor, fewgrasp::Policy, ...)
/// and has a constructor MyExecutor(const fewgrasp::plugin::Params&).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fewgrasp/plugin/params.h"

namespace fewgrasp::plugin {

/// Bumped whenever a kind interface or the descriptor changes layout or meaning.
inline constexpr std::uint32_t kPluginApiVersion = 1;
/// The symbol every plugin library exports.
inline constexpr const char* kEntrySymbol = "fewgrasp_plugin_descriptor";

/// The kinds of plugin the core knows how to use.
enum class PluginKind { Policy, Decoder, Executor, SceneSource, Planner };
/// "policy", "decoder", "executor", "scene", "planner".
std::string toString(PluginKind kind);
/// Inverse of toString; false if `text` names no kind.
bool parseKind(const std::string& text, PluginKind& kind);

/// Common base of every plugin instance; kind interfaces derive from it.
class PluginBase {
 public:
  virtual ~PluginBase();
};

/// Maps a kind interface to its PluginKind; specialised next to each interface.
template <typename Interface> struct KindOf;

/// Builds an instance from validated parameters.
using Factory = std::function<std::unique_ptr<PluginBase>(const Params&)>;

/// One plugin a library provides.
struct Registration {
  PluginKind kind = PluginKind::Policy;
  std::string name;
  std::string version;
  std::string description;
  ParamSchema params;
  Factory factory;
};

/// Collects a library's registrations inside its entry function.
class RegistrationList {
 public:
  /// Registers T (a class deriving from a kind interface, constructible from Params).
  template <typename T>
  void add(std::string name, std::string version, std::string description, ParamSchema params) {
    Registration r;
    r.kind = KindOf<typename T::Interface>::value;
    r.name = std::move(name);
    r.version = std::move(version);
    r.description = std::move(description);
    r.params = std::move(params);
    r.factory = [](const Params& p) -> std::unique_ptr<PluginBase> { return std::make_unique<T>(p); };
    items.push_back(std::move(r));
  }
  std::vector<Registration> items;
};

/// What the entry returns. The sizes let the core refuse a library built against headers
/// whose types differ in layout from its own, even at the same API version.
struct PluginDescriptor {
  std::uint32_t api_version;
  std::uint32_t sizeof_descriptor;
  std::uint32_t sizeof_registration;
  std::uint32_t sizeof_param_spec;
  const RegistrationList* registrations;
};

using EntryFunction = const PluginDescriptor* (*)();

}  // namespace fewgrasp::plugin

#define FEWGRASP_PLUGIN_ENTRY(fn)                                                              \
  static void fn##_impl(::fewgrasp::plugin::RegistrationList& fn);                             \
  extern "C" __attribute__((visibility("default"))) const ::fewgrasp::plugin::PluginDescriptor* \
  fewgrasp_plugin_descriptor() {                                                               \
    static const ::fewgrasp::plugin::RegistrationList list = [] {                              \
      ::fewgrasp::plugin::RegistrationList l;                                                  \
      fn##_impl(l);                                                                            \
      return l;                                                                                \
    }();                                                                                       \
    static const ::fewgrasp::plugin::PluginDescriptor d{                                       \
        ::fewgrasp::plugin::kPluginApiVersion,                                                 \
        sizeof(::fewgrasp::plugin::PluginDescriptor),                                          \
        sizeof(::fewgrasp::plugin::Registration), sizeof(::fewgrasp::plugin::ParamSpec), &list}; \
    return &d;                                                                                 \
  }                                                                                            \
  static void fn##_impl(::fewgrasp::plugin::RegistrationList& fn)
