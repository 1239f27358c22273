// `fewgrasp eval CONFIG`: the paper's Table I for one or more policies on a dataset.
//
//     evaluation: { dataset: ../../build/datasets/default, output: out/eval, shots: [1, 5] }
//     policies:
//       - { name: IGML-P,  plugin: igml_p,  params: { checkpoint: ../../plugins/policy/igml/models/igml_p_compact.pt } }
//       - { name: IGML-PN, plugin: igml_pn, params: { checkpoint: ../../plugins/policy/igml/models/igml_pn_compact.pt } }
//     decoder: { plugin: single }            # optional; default: argmax of the maps
#include <algorithm>
#include <cctype>
#include <iostream>
#include <map>
#include <numeric>
#include <sstream>

#include <spdlog/spdlog.h>

#include "command.h"
#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/csv.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/core/progress.h"
#include "fewgrasp/dataset/check.h"
#include "fewgrasp/dataset/dataset.h"
#include "fewgrasp/evaluation/calibration_fit.h"
#include "fewgrasp/evaluation/table.h"
#include "fewgrasp/evaluation/task_evaluation.h"
#include "fewgrasp/pipeline/yaml_config.h"

namespace fewgrasp::cli {
namespace {

struct EvalOptions {
  std::string config;
  std::string output;
  int max_tasks = 0;
  bool check_only = false;
};

struct PolicyChoice {
  std::string name, plugin;
  plugin::Params params;
};

/// The Table I column of a task: split and clutter (N / C / D), or Noise / Trained.
std::string columnOf(const dataset::Task& t) { return evaluation::tableColumn(t.split, dataset::toString(t.clutter)); }

/// Whether an object belongs to a family no training task uses, by its pool in objects.yaml.
std::string familyGroup(const dataset::ObjectInfo* o) {
  if (!o) return "unknown";
  return o->pool == "unseen_validation" || o->pool == "unseen_test" ? "unseen" : "seen";
}

void runEval(const EvalOptions& o) {
  YamlConfig cfg = YamlConfig::load(o.config);
  const YAML::Node& root = cfg.root();
  if (!root.IsMap()) {
    cfg.problem(root, "", "an evaluation file must be a YAML map with keys evaluation, policies, decoder");
    cfg.throwIfProblems();
  }
  cfg.checkKeys(root, "", {"evaluation", "policies", "decoder"});
  plugin::ParamSchema schema;
  schema.path("dataset", std::nullopt, "dataset folder");
  schema.path("output", std::string(""), "folder for table.md, table.csv and examples.csv");
  schema.integers("shots", std::vector<std::int64_t>{1, 5}, "support shots to evaluate").range(1, 20);
  schema.texts("splits", std::vector<std::string>{"test1", "test2", "noise", "train"},
               "splits to evaluate (train = the 'Trained' column, on the held-out examples; val_unseen, "
               "test1_unseen, test2_unseen = the held-out families)");
  schema.integer("max_tasks", 0, "evaluate at most this many tasks per split (0 = all)").atLeast(0);
  const plugin::Params ep = cfg.readParams(schema, root["evaluation"], "evaluation");
  for (const auto& s : ep.get<std::vector<std::string>>("splits"))
    try {
      evaluation::tableColumns({s});
    } catch (const InputError& e) {
      cfg.problem(root["evaluation"]["splits"], "evaluation.splits", e.what());
    }

  std::vector<PolicyChoice> policies;
  const YAML::Node pn = root["policies"];
  if (!pn || !pn.IsSequence() || pn.size() == 0) {
    cfg.problem(pn ? pn : root, "policies", "expected a list of { name: LABEL, plugin: NAME, params: {...} }");
  } else {
    for (std::size_t i = 0; i < pn.size(); ++i) {
      const std::string key = "policies[" + std::to_string(i) + "]";
      const YAML::Node n = pn[i];
      if (!n.IsMap() || !n["plugin"]) {
        cfg.problem(n, key, "expected a map with at least 'plugin'");
        continue;
      }
      cfg.checkKeys(n, key, {"name", "plugin", "params"});
      PolicyChoice c;
      c.plugin = n["plugin"].as<std::string>();
      c.name = n["name"] ? n["name"].as<std::string>() : c.plugin;
      try {
        const auto& e = registry().find(plugin::PluginKind::Policy, c.plugin);
        c.params = cfg.readParams(e.registration.params, n["params"], key + ".params");
        policies.push_back(c);
      } catch (const plugin::PluginError& e) {
        cfg.problem(n["plugin"], key + ".plugin", e.what());
      }
    }
  }
  std::optional<PolicyChoice> decoder;
  if (const YAML::Node dn = root["decoder"]) {
    cfg.checkKeys(dn, "decoder", {"plugin", "params"});
    if (!dn["plugin"]) cfg.problem(dn, "decoder.plugin", "missing; expected the name of a decoder plugin");
    else {
      PolicyChoice c;
      c.plugin = dn["plugin"].as<std::string>();
      try {
        const auto& e = registry().find(plugin::PluginKind::Decoder, c.plugin);
        c.params = cfg.readParams(e.registration.params, dn["params"], "decoder.params");
        decoder = c;
      } catch (const plugin::PluginError& e) {
        cfg.problem(dn["plugin"], "decoder.plugin", e.what());
      }
    }
  }
  cfg.throwIfProblems();
  const std::filesystem::path out = o.output.empty() ? ep.path("output") : std::filesystem::path(o.output);
  if (out.empty()) throw InputError(o.config + ": no output folder: set evaluation.output or pass --output");
  const dataset::Dataset ds = dataset::Dataset::open(ep.path("dataset"));
  const auto splits = ep.get<std::vector<std::string>>("splits");
  const auto shots = ep.get<std::vector<std::int64_t>>("shots");
  const int max_tasks = o.max_tasks ? o.max_tasks : ep.get<int>("max_tasks");
  std::vector<const dataset::Task*> tasks;
  for (const auto& s : splits) {
    if (!ds.hasSplit(s)) throw InputError(ep.path("dataset").string() + ": dataset has no split '" + s + "'");
    const auto& ts = ds.tasks(s);
    for (std::size_t i = 0; i < ts.size() && (max_tasks == 0 || int(i) < max_tasks); ++i) tasks.push_back(&ts[i]);
  }
  if (o.check_only) {
    std::cout << o.config << ": valid evaluation of " << policies.size() << " polic(ies) on " << tasks.size()
              << " tasks\n";
    return;
  }
  // The labels are read through dataset check's validation: corrupt data scores plausibly.
  dataset::CheckOptions check;
  check.splits = splits;
  check.max_tasks_per_split = std::size_t(max_tasks);
  dataset::requireValid(ep.path("dataset"), check, "eval");
  std::shared_ptr<Decoder> dec;
  if (decoder) dec = registry().create<Decoder>(decoder->plugin, decoder->params);

  evaluation::SuccessTable table(evaluation::tableColumns(splits));
  // Per target family: how often a branch whose target is of that family was right. Rows are
  // (family, seen / unseen), columns the policies' shot counts.
  std::vector<std::string> runColumns;
  for (const PolicyChoice& pc : policies)
    for (const std::int64_t k : shots) runColumns.push_back(pc.name + " " + std::to_string(k) + "-shot");
  evaluation::SuccessTable families(runColumns, {"Target family", "Group"});
  std::ostringstream examples;
  examples << "method,shots,split,task,column,example,success,o1_status,o2_status,o1_position_cells,o2_position_cells,"
              "o1_angle_deg,o2_angle_deg,o1_on,o2_on\n";
  // Branch o1's confidence and whether o1 was right, per policy and shots: the reliability
  // diagrams and expected calibration errors written after the table.
  std::map<std::string, std::pair<std::vector<double>, std::vector<bool>>> confidence;
  // Every policy is made (its checkpoint loaded and matched to its parameters) before the first
  // is evaluated: a checkpoint that does not fit fails at once, not after the policies before it
  // have run for minutes and their results are lost.
  std::vector<std::shared_ptr<Policy>> made;
  for (const PolicyChoice& pc : policies) made.push_back(registry().create<Policy>(pc.plugin, pc.params));
  Progress progress("evaluation", policies.size() * shots.size() * tasks.size());
  std::size_t done = 0;
  for (std::size_t pi = 0; pi < policies.size(); ++pi) {
    const PolicyChoice& pc = policies[pi];
    std::shared_ptr<Policy> policy = std::move(made[pi]);
    for (const std::int64_t k : shots) {
      const std::string shot_label = std::to_string(k) + "-shot";
      for (const dataset::Task* t : tasks) {
        const int usable = std::min<int>(int(k), int(t->support.size()));
        const auto r = evaluation::evaluateTask(*policy, *t, usable, ds.camera(), dec.get());
        for (const auto& e : r.examples) {
          table.at(pc.name, shot_label, columnOf(*t)).add(e.judgement.success());
          if (!e.predictions.empty() && e.predictions[0] && !e.judgement.branches.empty()) {
            auto& [sc, ok] = confidence[pc.name + " " + shot_label];
            sc.push_back(std::clamp(e.predictions[0]->score, 0.0, 1.0));
            ok.push_back(e.judgement.branches[0].correct());
          }
          const auto& b = e.judgement.branches;
          for (std::size_t i = 0; i < b.size() && i < 2; ++i) {
            const dataset::ObjectInfo* o = ds.object(t->targets[i]);
            families.at(o ? o->family : t->targets[i], familyGroup(o), pc.name + " " + shot_label).add(b[i].correct());
          }
          examples << csvField(pc.name) << "," << shot_label << "," << t->split << "," << t->id << ","
                   << columnOf(*t) << "," << csvField(e.example_id) << "," << (e.judgement.success() ? 1 : 0);
          for (std::size_t i = 0; i < 2; ++i) examples << "," << (i < b.size() ? evaluation::toString(b[i].status) : "");
          for (std::size_t i = 0; i < 2; ++i) examples << "," << (i < b.size() ? b[i].position_error_cells : 0.0);
          for (std::size_t i = 0; i < 2; ++i) examples << "," << (i < b.size() ? b[i].angle_error_deg : 0.0);
          for (std::size_t i = 0; i < 2; ++i)
            examples << "," << (i < e.landings.size() ? csvField(evaluation::toString(e.landings[i])) : std::string());
          examples << "\n";
        }
        progress.update(++done, pc.name + " " + shot_label + " " + t->split + "/" + t->id);
      }
    }
  }
  progress.finish();
  const std::string md = table.toMarkdown();
  // Families grouped seen first, each group in the order the tasks met them.
  evaluation::SuccessTable byFamily(runColumns, {"Target family", "Group"});
  for (const char* group : {"seen", "unseen", "unknown"})
    for (const auto& [family, g] : families.rows())
      if (g == group)
        for (const auto& c : runColumns) byFamily.at(family, g, c) = families.get(family, g, c);
  const std::string familyMd = byFamily.toMarkdown();
  writeTextAtomically(out / "table.md", md);
  writeTextAtomically(out / "table.csv", table.toCsv());
  writeTextAtomically(out / "families.md", familyMd);
  writeTextAtomically(out / "families.csv", byFamily.toCsv());
  writeTextAtomically(out / "examples.csv", examples.str());
  std::ostringstream cal;
  cal << "| policy | examples | o1 right | mean o1 confidence | ECE (10 bins) | diagram |\n|---|---|---|---|---|---|\n";
  for (const auto& [label, data] : confidence) {
    const auto& [sc, ok] = data;
    std::string file = "reliability_" + label + ".png";
    for (char& ch : file) if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '_' && ch != '-') ch = '_';
    writePngAtomically(out / file, evaluation::reliabilityDiagram(sc, {}, ok));
    const double mean = std::accumulate(sc.begin(), sc.end(), 0.0) / double(sc.size());
    cal << "| " << label << " | " << sc.size() << " | " << std::count(ok.begin(), ok.end(), true) << " | "
        << mean << " | " << evaluation::expectedCalibrationError(sc, ok) << " | " << file << " |\n";
  }
  writeTextAtomically(out / "calibration.md", cal.str());
  std::cout << md << "\nBranches right by target family:\n" << familyMd
            << "\nConfidence of o1 against o1 right (scores as the policy gives them):\n" << cal.str()
            << "\nwritten: " << (out / "table.md").string() << ", " << (out / "table.csv").string() << ", "
            << (out / "families.md").string() << ", " << (out / "families.csv").string() << ", "
            << (out / "examples.csv").string() << ", " << (out / "calibration.md").string() << "\n";
}

void addEvalCommand(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<EvalOptions>();
  auto* cmd = app.add_subcommand(
      "eval",
      "Evaluate policies with the paper's metric (position and width within 2 cells, rotation within 24 degrees, "
      "both o1 and o2 right without confusion) on a dataset's test sets; prints Table I (N / C / D for Test Sets 1 "
      "and 2, Noise, Trained; U-TS1, U-TS2, U-Val for the held-out families; 1-shot and 5-shot), the share of "
      "branches right per target family, and writes table.md, table.csv, families.md, families.csv, examples.csv and, "
      "per policy and shots, a reliability diagram of o1's confidence (reliability_*.png) with its expected "
      "calibration error (calibration.md). The YAML file has "
      "keys evaluation {dataset, output, shots, splits, max_tasks}, policies [{name, plugin, params}], decoder.");
  cmd->add_option("CONFIG", o->config, "Evaluation file (.yaml)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--output", o->output, "Output folder (overrides evaluation.output)");
  cmd->add_option("--max-tasks", o->max_tasks, "At most this many tasks per split (quick checks)")->check(CLI::Range(0, 1000));
  cmd->add_flag("--check", o->check_only, "Validate the file and exit");
  cmd->callback([o] { runEval(*o); });
}

}  // namespace

FEWGRASP_COMMAND(40, addEvalCommand);
}  // namespace fewgrasp::cli
