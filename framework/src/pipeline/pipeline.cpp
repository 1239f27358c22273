#include "fewgrasp/pipeline/pipeline.h"

#include <map>
#include <sstream>

#include <spdlog/spdlog.h>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/csv.h"
#include "fewgrasp/core/staged_folder.h"
#include "fewgrasp/evaluation/statistics.h"
#include "fewgrasp/pipeline/yaml_config.h"
#include "fewgrasp/scene/scene_source.h"

namespace fs = std::filesystem;
using fewgrasp::plugin::PluginKind;

namespace fewgrasp {

namespace {

struct SectionRule {
  const char* key;
  PluginKind kind;
  bool required;
};
constexpr SectionRule kSections[] = {
    {"scene", PluginKind::SceneSource, true}, {"policy", PluginKind::Policy, true},
    {"decoder", PluginKind::Decoder, true},   {"planner", PluginKind::Planner, false},
    {"executor", PluginKind::Executor, true},
};

std::optional<PluginChoice> readSection(YamlConfig& cfg, const plugin::Registry& registry,
                                        const SectionRule& rule) {
  const YAML::Node node = cfg.root()[rule.key];
  if (!node.IsDefined() || node.IsNull()) {
    if (rule.required)
      cfg.problem(cfg.root(), rule.key,
                  std::string("missing required section '") + rule.key + "'; expected a map with 'plugin: NAME' naming a " +
                      plugin::toString(rule.kind) + " plugin (available: " +
                      [&] { std::string s; for (auto& n : registry.names(rule.kind)) s += (s.empty() ? "" : ", ") + n; return s.empty() ? std::string("none") : s; }() + ")");
    return std::nullopt;
  }
  if (!node.IsMap()) {
    cfg.problem(node, rule.key, "expected a map with keys 'plugin' and 'params'");
    return std::nullopt;
  }
  cfg.checkKeys(node, rule.key, {"plugin", "params"});
  const YAML::Node name = node["plugin"];
  if (!name.IsDefined() || !name.IsScalar()) {
    cfg.problem(name.IsDefined() ? name : node, std::string(rule.key) + ".plugin",
                "missing plugin name; expected 'plugin: NAME' naming a " + plugin::toString(rule.kind) + " plugin");
    return std::nullopt;
  }
  const plugin::PluginEntry* entry = nullptr;
  try {
    entry = &registry.find(rule.kind, name.Scalar());
  } catch (const plugin::PluginError& e) {
    cfg.problem(name, std::string(rule.key) + ".plugin", e.what());
    return std::nullopt;
  }
  PluginChoice choice;
  choice.kind = rule.kind;
  choice.plugin = name.Scalar();
  choice.params = cfg.readParams(entry->registration.params, node["params"], std::string(rule.key) + ".params");
  return choice;
}

}  // namespace

int PipelineResult::successes() const {
  int n = 0;
  for (const auto& e : episodes) n += e.success ? 1 : 0;
  return n;
}

PipelineSpec loadPipeline(const fs::path& file, const plugin::Registry& registry) {
  YamlConfig cfg = YamlConfig::load(file);
  PipelineSpec spec;
  spec.file = cfg.file();
  if (!cfg.root().IsMap()) {
    cfg.problem(cfg.root(), "", "a pipeline file must be a YAML map with sections scene, policy, decoder, executor");
    cfg.throwIfProblems();
  }
  cfg.checkKeys(cfg.root(), "", {"name", "seed", "output", "episodes", "scene", "policy", "decoder", "planner", "executor"});

  plugin::ParamSchema top;
  top.text("name", std::nullopt, "name of the pipeline, used in reports");
  top.integer("seed", 0, "seed for everything random in the run").atLeast(0);
  top.path("output", std::string("out"), "output folder for the report and figures");
  top.integer("episodes", 0, "number of episodes to run; 0 = every episode of the scene").atLeast(0);
  // The top-level keys are read with the same validation as plugin parameters; the map is
  // filtered to them so section keys are not reported as unknown parameters.
  YAML::Node scalars(YAML::NodeType::Map);
  for (const char* k : {"name", "seed", "output", "episodes"})
    if (cfg.root()[k].IsDefined()) scalars[k] = cfg.root()[k];
  const plugin::Params p = cfg.readParams(top, scalars, "pipeline");
  if (p.has("name")) spec.name = p.get<std::string>("name");
  if (p.has("seed")) spec.seed = std::uint64_t(p.get<std::int64_t>("seed"));
  // Without 'output', results go to out/<name> beside the pipeline file.
  spec.output = cfg.root()["output"].IsDefined() && p.has("output") ? p.path("output")
                                                                     : cfg.folder() / "out" / spec.name;
  // "" (or ".") would make the pipeline's own folder the run's output, replaced by each run.
  auto asFolder = [](const fs::path& f) { return (f / "").lexically_normal(); };
  if (const YAML::Node o = cfg.root()["output"];
      o.IsDefined() && o.IsScalar() && asFolder(spec.output) == asFolder(cfg.folder()))
    cfg.problem(o, "output", "value '" + o.Scalar() + "' is the pipeline's own folder; expected a folder for the run's "
                             "results, such as out/" + (spec.name.empty() ? std::string("run") : spec.name));
  if (p.has("episodes") && p.get<std::int64_t>("episodes") > 0)
    spec.episodes = std::size_t(p.get<std::int64_t>("episodes"));

  for (const SectionRule& rule : kSections) {
    auto choice = readSection(cfg, registry, rule);
    if (!choice) continue;
    const std::string key = rule.key;
    if (key == "scene") spec.scene = *choice;
    else if (key == "policy") spec.policy = *choice;
    else if (key == "decoder") spec.decoder = *choice;
    else if (key == "planner") spec.planner = *choice;
    else spec.executor = *choice;
  }
  cfg.throwIfProblems();
  return spec;
}

PipelineResult runPipeline(const PipelineSpec& spec, const plugin::Registry& registry) {
  auto scene = registry.create<SceneSource>(spec.scene.plugin, spec.scene.params);
  auto policy = registry.create<Policy>(spec.policy.plugin, spec.policy.params);
  auto decoder = registry.create<Decoder>(spec.decoder.plugin, spec.decoder.params);
  auto executor = registry.create<Executor>(spec.executor.plugin, spec.executor.params);
  std::shared_ptr<MotionPlanner> planner;
  if (spec.planner) planner = registry.create<MotionPlanner>(spec.planner->plugin, spec.planner->params);

  const std::size_t available = scene->episodeCount();
  const std::size_t n = spec.episodes ? *spec.episodes : available;
  if (n > available)
    throw InputError(spec.file.string() + ": episodes: " + std::to_string(n) + " asked for, but scene '" +
                     spec.scene.plugin + "' has " + std::to_string(available));

  // This run's files go to a fresh folder beside spec.output, renamed into place at the end:
  // a killed run leaves the earlier report and its figures as they were.
  StagedFolder folder(spec.output, StagedFolder::Replace::EarlierRun);
  Report report(folder.path());
  PipelineResult result;
  spdlog::info("pipeline '{}': {} episode(s), scene {}, policy {}, decoder {}, executor {}{}", spec.name, n,
               spec.scene.plugin, spec.policy.plugin, spec.decoder.plugin, spec.executor.plugin,
               planner ? ", planner " + planner->describe() : std::string());
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t seed = spec.seed * 1000003ULL + i;
    auto env = scene->open(i, seed);
    ExecutionContext ctx{*env, *policy, *decoder, planner.get(), report, seed, int(i)};
    EpisodeResult r = executor->run(ctx);
    if (r.episode_id.empty()) r.episode_id = env->id();
    spdlog::info("episode {}/{} {}: {}{}{}", i + 1, n, r.episode_id, r.success ? "success" : "failure",
                 r.message.empty() ? "" : " - ", r.message);
    result.episodes.push_back(std::move(r));
  }

  // Metrics are summed over episodes; columns are the union of names in first-seen order.
  std::vector<std::string> columns;
  std::map<std::string, double> totals;
  for (const auto& e : result.episodes)
    for (const auto& [k, v] : e.metrics) {
      if (!totals.count(k)) columns.push_back(k);
      totals[k] += v;
    }
  std::ostringstream csv;
  csv << "episode,id,success";
  for (const auto& c : columns) csv << "," << csvField(c);
  csv << ",message\n";
  for (std::size_t i = 0; i < result.episodes.size(); ++i) {
    const auto& e = result.episodes[i];
    csv << i << "," << csvField(e.episode_id) << "," << (e.success ? 1 : 0);
    for (const auto& c : columns) {
      double v = 0;
      bool found = false;
      for (const auto& [k, x] : e.metrics) if (k == c) { v = x; found = true; }
      csv << ",";
      if (found) csv << v;
    }
    csv << "," << csvField(e.message) << "\n";
  }
  writeTextAtomically(folder.path() / "results.csv", csv.str());

  std::ostringstream md;
  md << "# " << spec.name << "\n\n"
     << "Pipeline `" << spec.file.string() << "`, seed " << spec.seed << ".\n\n"
     << "| section | plugin |\n|---|---|\n"
     << "| scene | " << spec.scene.plugin << " |\n| policy | " << spec.policy.plugin << " |\n"
     << "| decoder | " << spec.decoder.plugin << " |\n| executor | " << spec.executor.plugin << " |\n";
  if (planner) md << "| planner | " << planner->describe() << " |\n";
  md << "\n**Episodes: " << result.successes() << "/" << result.episodes.size() << " succeeded** ("
     << evaluation::formatRate(evaluation::wilsonInterval(std::size_t(result.successes()), result.episodes.size()))
     << ", Wilson 95 % interval).\n\n";
  result.summary = report.summary();
  for (const auto& f : report.figures()) result.figures.push_back(folder.finalName(f));
  if (!result.summary.empty()) {
    md << "| summary | value |\n|---|---|\n";
    for (const auto& [k, v] : result.summary) md << "| " << k << " | " << v << " |\n";
    md << "\n";
  }
  if (!columns.empty()) {
    md << "| metric | total |\n|---|---|\n";
    for (const auto& c : columns) md << "| " << c << " | " << totals[c] << " |\n";
    md << "\n";
  }
  md << "| # | episode | result | message |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < result.episodes.size(); ++i) {
    const auto& e = result.episodes[i];
    md << "| " << i << " | " << e.episode_id << " | " << (e.success ? "success" : "failure") << " | " << e.message << " |\n";
  }
  if (!report.notes().empty()) {
    md << "\n## Notes\n\n";
    for (const auto& n2 : report.notes()) md << "- " << n2 << "\n";
  }
  if (!report.figures().empty()) {
    md << "\n## Figures\n\n";
    for (const auto& f : report.figures())
      md << "![" << f.stem().string() << "](" << f.lexically_relative(folder.path()).string() << ")\n";
  }
  writeTextAtomically(folder.path() / "report.md", md.str());
  folder.commit();
  result.results_csv = folder.finalName(folder.path() / "results.csv");
  result.report_markdown = folder.finalName(folder.path() / "report.md");
  return result;
}

}  // namespace fewgrasp
