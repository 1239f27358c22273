// `fewgrasp compare CONFIG.yaml`: several policies on the same test sets, side by side.
#include <iostream>

#include "command.h"
#include "fewgrasp/evaluation/compare_config.h"
#include "fewgrasp/evaluation/compare_run.h"

namespace fewgrasp::cli {
namespace {

struct CompareOptions {
  std::string config;
  int max_tasks = 0;
  bool check_only = false;
};

void addCompareCommand(CLI::App& app, const GlobalOptions&) {
  auto opts = std::make_shared<CompareOptions>();
  auto* cmd = app.add_subcommand(
      "compare",
      "Run several policies (e.g. IGML-P, IGML-PN, GR-ConvNet, template matching) on the same test sets with "
      "the same seeds; print a Table I-like table and a Table II-like summary, write table.md, table.csv, "
      "results.csv and one figure per task (support, scene, each policy's confidence map, predicted and true "
      "grasps). See examples/compare/ for a config.");
  cmd->add_option("CONFIG", opts->config, "Compare file (.yaml): dataset, splits, shots, policies with decoders")
      ->required();
  cmd->add_option("--max-tasks", opts->max_tasks, "Evaluate only the first N tasks of each split (0 = as configured)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--check", opts->check_only, "Validate the config against the plugins and exit");
  cmd->callback([opts] {
    const evaluation::CompareConfig config = evaluation::loadCompareConfig(opts->config, registry());
    if (opts->check_only) {
      std::cout << config.file.string() << ": valid compare config '" << config.name << "' with "
                << config.policies.size() << " policies\n";
      return;
    }
    const evaluation::ComparisonResult r = evaluation::runComparison(config, registry(), opts->max_tasks);
    std::cout << r.markdown << "\n"
              << "table:   " << r.table_markdown.string() << "\n"
              << "csv:     " << r.table_csv.string() << ", " << r.results_csv.string() << "\n"
              << "figures: " << r.figures.size() << " in " << r.figures_dir.string() << "\n";
  });
}

}  // namespace

FEWGRASP_COMMAND(60, addCompareCommand);

}  // namespace fewgrasp::cli
