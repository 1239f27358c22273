#include "fewgrasp/evaluation/compare_config.h"

#include <set>

#include "fewgrasp/dataset/dataset.h"
#include "fewgrasp/pipeline/yaml_config.h"

namespace fewgrasp::evaluation {
namespace {

// The dataset format's split names in one line, for messages.
std::string splitList() {
  std::string out;
  for (const char* s : dataset::kSplits) out += std::string(out.empty() ? "" : ", ") + s;
  return out;
}

using plugin::PluginKind;

std::string available(const plugin::Registry& registry, PluginKind kind) {
  std::string s;
  for (const auto& n : registry.names(kind)) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

/// A {plugin: NAME, params: {...}} map (or the policy entry itself, which has more keys).
bool readChoice(YamlConfig& cfg, const plugin::Registry& registry, const YAML::Node& node, PluginKind kind,
                const std::string& key, PluginChoice& out) {
  const YAML::Node name = node["plugin"];
  if (!name.IsDefined() || !name.IsScalar()) {
    cfg.problem(name.IsDefined() ? name : node, key + ".plugin",
                "missing plugin name; expected 'plugin: NAME' naming a " + plugin::toString(kind) +
                    " plugin (available: " + available(registry, kind) + ")");
    return false;
  }
  const plugin::PluginEntry* entry = nullptr;
  try {
    entry = &registry.find(kind, name.Scalar());
  } catch (const plugin::PluginError& e) {
    cfg.problem(name, key + ".plugin", e.what());
    return false;
  }
  out.kind = kind;
  out.plugin = name.Scalar();
  out.params = cfg.readParams(entry->registration.params, node["params"], key + ".params");
  return true;
}

}  // namespace

CompareConfig loadCompareConfig(const std::filesystem::path& file, const plugin::Registry& registry) {
  YamlConfig cfg = YamlConfig::load(file);
  CompareConfig c;
  c.file = cfg.file();
  if (!cfg.root().IsMap()) {
    cfg.problem(cfg.root(), "", "a compare file must be a YAML map with keys dataset and policies");
    cfg.throwIfProblems();
  }
  const std::vector<std::string> top_keys = {"name", "dataset", "output", "seed", "splits",
                                             "shots", "max_tasks", "figures", "single_object_scenes",
                                             "single_object_pool", "policies"};
  cfg.checkKeys(cfg.root(), "", top_keys);

  plugin::ParamSchema top;
  top.text("name", std::string("compare"), "name of the comparison, used in reports");
  top.path("dataset", std::nullopt, "dataset folder (fewgrasp dataset format)");
  top.path("output", std::string(), "output folder (default: out/<name> beside this file)");
  top.integer("seed", 0, "seed given to every policy run").atLeast(0);
  top.texts("splits", std::vector<std::string>{"test1", "test2"}, "splits to evaluate");
  top.integers("shots", std::vector<std::int64_t>{1, 5}, "support shots for policies that need support").range(1, 100);
  top.integer("max_tasks", 0, "tasks per split (first ones); 0 = every task").atLeast(0);
  top.flag("figures", true, "write one PNG per task");
  top.integer("single_object_scenes", 0, "single-object scenes for indiscriminate grasping (0 = skip)").range(0, 100000);
  top.text("single_object_pool", std::string("test"), "pool of the single objects").oneOf({"test", "train"});
  YAML::Node scalars(YAML::NodeType::Map);
  for (const auto& k : top_keys)
    if (k != "policies" && cfg.root()[k].IsDefined()) scalars[k] = cfg.root()[k];
  const plugin::Params p = cfg.readParams(top, scalars, "compare");
  if (p.has("name")) c.name = p.get<std::string>("name");
  if (p.has("dataset")) c.dataset = p.path("dataset");
  if (p.has("output")) c.output = p.path("output");
  if (c.output.empty()) c.output = cfg.folder() / "out" / c.name;
  if (p.has("seed")) c.seed = std::uint64_t(p.get<std::int64_t>("seed"));
  if (p.has("max_tasks")) c.max_tasks = int(p.get<std::int64_t>("max_tasks"));
  if (p.has("figures")) c.figures = p.get<bool>("figures");
  if (p.has("single_object_scenes")) c.single_object_scenes = int(p.get<std::int64_t>("single_object_scenes"));
  if (p.has("single_object_pool")) c.single_object_pool = p.get<std::string>("single_object_pool");
  if (p.has("shots"))
    for (auto s : p.get<std::vector<std::int64_t>>("shots")) c.shots.push_back(int(s));
  if (p.has("splits")) {
    const std::set<std::string> known(dataset::kSplits.begin(), dataset::kSplits.end());
    for (const auto& s : p.get<std::vector<std::string>>("splits")) {
      if (!known.count(s))
        cfg.problem(cfg.root()["splits"], "splits", "unknown split '" + s + "'; expected one of " + splitList());
      c.splits.push_back(s);
    }
  }

  const YAML::Node list = cfg.root()["policies"];
  if (!list.IsDefined() || !list.IsSequence() || list.size() == 0) {
    cfg.problem(list.IsDefined() ? list : cfg.root(), "policies",
                "expected a non-empty list of {label, plugin, params, decoder} entries");
  } else {
    std::set<std::string> labels;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node entry = list[i];
      const std::string key = "policies[" + std::to_string(i) + "]";
      if (!entry.IsMap()) {
        cfg.problem(entry, key, "expected a map with keys label, plugin, params, decoder");
        continue;
      }
      cfg.checkKeys(entry, key, {"label", "plugin", "params", "decoder", "indiscriminate"});
      ComparedPolicy cp;
      const bool ok_policy = readChoice(cfg, registry, entry, PluginKind::Policy, key, cp.policy);
      cp.label = entry["label"].IsDefined() && entry["label"].IsScalar() ? entry["label"].Scalar() : cp.policy.plugin;
      if (!labels.insert(cp.label).second)
        cfg.problem(entry["label"].IsDefined() ? entry["label"] : entry, key + ".label",
                    "label '" + cp.label + "' is used twice; expected a unique label per policy");
      if (entry["indiscriminate"].IsDefined()) {
        plugin::ParamSchema flag;
        flag.flag("indiscriminate", true, "also run unadapted on single-object scenes");
        YAML::Node one(YAML::NodeType::Map);
        one["indiscriminate"] = entry["indiscriminate"];
        const plugin::Params fp = cfg.readParams(flag, one, key);
        if (fp.has("indiscriminate")) cp.indiscriminate = fp.get<bool>("indiscriminate");
      }
      const YAML::Node dec = entry["decoder"];
      bool ok_decoder = false;
      if (!dec.IsDefined() || !dec.IsMap()) {
        cfg.problem(dec.IsDefined() ? dec : entry, key + ".decoder",
                    "expected a map 'decoder: {plugin: NAME, params: {...}}' naming a decoder plugin (available: " +
                        available(registry, PluginKind::Decoder) + ")");
      } else {
        cfg.checkKeys(dec, key + ".decoder", {"plugin", "params"});
        ok_decoder = readChoice(cfg, registry, dec, PluginKind::Decoder, key + ".decoder", cp.decoder);
      }
      if (ok_policy && ok_decoder) c.policies.push_back(std::move(cp));
    }
  }
  cfg.throwIfProblems();
  return c;
}

}  // namespace fewgrasp::evaluation
