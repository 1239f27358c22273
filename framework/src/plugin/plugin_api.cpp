#include "fewgrasp/plugin/plugin_api.h"

namespace fewgrasp::plugin {

PluginBase::~PluginBase() = default;

std::string toString(PluginKind kind) {
  switch (kind) {
    case PluginKind::Policy: return "policy";
    case PluginKind::Decoder: return "decoder";
    case PluginKind::Executor: return "executor";
    case PluginKind::SceneSource: return "scene";
    case PluginKind::Planner: return "planner";
  }
  return "?";
}

bool parseKind(const std::string& text, PluginKind& kind) {
  for (PluginKind k : {PluginKind::Policy, PluginKind::Decoder, PluginKind::Executor,
                       PluginKind::SceneSource, PluginKind::Planner})
    if (toString(k) == text) { kind = k; return true; }
  return false;
}

}  // namespace fewgrasp::plugin
