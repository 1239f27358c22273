// `fewgrasp paired A/results.csv B/results.csv`: two runs on the same scenes, McNemar's test.
#include <iostream>

#include "command.h"
#include "fewgrasp/evaluation/paired_runs.h"

namespace fewgrasp::cli {
namespace {

struct PairedOptions {
  std::string a, b, name_a, name_b;
};

void addPairedCommand(CLI::App& app, const GlobalOptions&) {
  auto opts = std::make_shared<PairedOptions>();
  auto* cmd = app.add_subcommand(
      "paired",
      "Compare two `fewgrasp run` results on the same scenes (two policies or settings, same scene seed): each "
      "success rate with its Wilson 95 % interval and McNemar's exact test on the episodes paired by id");
  cmd->add_option("A", opts->a, "results.csv of the first run")->required()->check(CLI::ExistingFile);
  cmd->add_option("B", opts->b, "results.csv of the second run")->required()->check(CLI::ExistingFile);
  cmd->add_option("--name-a", opts->name_a, "Label of the first run (default: its file)");
  cmd->add_option("--name-b", opts->name_b, "Label of the second run (default: its file)");
  cmd->callback([opts] {
    const auto a = evaluation::readRunOutcomes(opts->a);
    const auto b = evaluation::readRunOutcomes(opts->b);
    std::cout << evaluation::formatPairedRuns(evaluation::pairRuns(a, b), opts->name_a.empty() ? opts->a : opts->name_a,
                                              opts->name_b.empty() ? opts->b : opts->name_b);
  });
}

}  // namespace

FEWGRASP_COMMAND(55, addPairedCommand);

}  // namespace fewgrasp::cli
