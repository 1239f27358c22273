#pragma once
/// @file YAML pipelines: which plugins to use with which parameters, validated before running.
///
///     name: pick_demo
///     seed: 7
///     output: out/pick_demo          # relative to this file's folder
///     episodes: 10                   # optional; default: every episode of the scene
///     scene:    { plugin: experiment_scenes, params: { scenario: pick_place } }
///     policy:   { plugin: igml_p,          params: { checkpoint: ../models/igml_p.pt } }
///     decoder:  { plugin: single,          params: { threshold: 0.8 } }
///     planner:  { plugin: ompl_ur5 }     # optional
///     executor: { plugin: pick }
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fewgrasp/executor/executor.h"
#include "fewgrasp/pipeline/diagnostics.h"
#include "fewgrasp/plugin/registry.h"

namespace fewgrasp {

/// One section of a pipeline: a plugin and its validated parameters.
struct PluginChoice {
  plugin::PluginKind kind = plugin::PluginKind::Policy;
  std::string plugin;
  plugin::Params params;
};

/// A validated pipeline file.
struct PipelineSpec {
  std::filesystem::path file;
  std::string name;
  std::uint64_t seed = 0;
  std::filesystem::path output;
  std::optional<std::size_t> episodes;
  PluginChoice scene, policy, decoder, executor;
  std::optional<PluginChoice> planner;
};

/// Reads and validates the whole file against the plugins' schemas; throws ValidationError
/// listing every problem (file:line, key path, value, expectation) before anything runs.
PipelineSpec loadPipeline(const std::filesystem::path& file, const plugin::Registry& registry);

/// What a run produced.
struct PipelineResult {
  std::vector<EpisodeResult> episodes;
  std::filesystem::path report_markdown, results_csv;
  std::vector<std::pair<std::string, std::string>> summary;  ///< the executor's headline figures
  std::vector<std::filesystem::path> figures;                ///< every PNG the run wrote
  int successes() const;
};

/// Instantiates the plugins, runs the executor on each episode, and writes report.md and
/// results.csv into spec.output.
PipelineResult runPipeline(const PipelineSpec& spec, const plugin::Registry& registry);

}  // namespace fewgrasp
