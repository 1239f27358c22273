// `fewgrasp run PIPELINE.yaml`: validate the whole pipeline, then run it and print the report.
#include <iostream>

#include "command.h"
#include "fewgrasp/pipeline/pipeline.h"

namespace fewgrasp::cli {
namespace {

struct RunOptions {
  std::string pipeline;
  bool check_only = false;
};

void addRunCommand(CLI::App& app, const GlobalOptions&) {
  auto opts = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand("run", "Run a YAML pipeline (scene, policy, decoder, planner, executor)");
  cmd->add_option("PIPELINE", opts->pipeline, "Pipeline file (.yaml)")->required();
  cmd->add_flag("--check", opts->check_only, "Validate the pipeline against the plugins and exit");
  cmd->callback([opts] {
    const PipelineSpec spec = loadPipeline(opts->pipeline, registry());
    if (opts->check_only) {
      std::cout << spec.file.string() << ": valid pipeline '" << spec.name << "'\n";
      return;
    }
    const PipelineResult r = runPipeline(spec, registry());
    std::cout << "pipeline '" << spec.name << "': " << r.successes() << "/" << r.episodes.size()
              << " episodes succeeded\n";
    for (const auto& [k, v] : r.summary) std::cout << k << ": " << v << "\n";
    std::cout << "report:  " << r.report_markdown.string() << "\n"
              << "results: " << r.results_csv.string() << "\n";
    if (!r.figures.empty()) {
      // Every picture, so that a person can open them straight from the terminal.
      std::cout << "pictures (" << r.figures.size() << "):\n";
      for (const auto& f : r.figures) std::cout << "  " << f.string() << "\n";
    }
  });
}

}  // namespace

FEWGRASP_COMMAND(10, addRunCommand);

}  // namespace fewgrasp::cli
