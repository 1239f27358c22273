#pragma once
/// @file The configuration of `fewgrasp compare`: which policies, on which test sets.
///
///     name: baselines
///     dataset: ../../data/default        # relative to this file
///     output: out/baselines              # relative to this file
///     seed: 1
///     splits: [test1, test2]             # any of train, test1, test2, noise
///     shots: [1, 5]                      # for policies that need support
///     max_tasks: 0                       # per split; 0 = every task
///     figures: true                      # one PNG per task
///     single_object_scenes: 100          # indiscriminate grasping of lone objects (0 = skip)
///     single_object_pool: test           # objects of the test (novel) or train pool
///     policies:
///       - label: IGML-P
///         plugin: igml_p
///         params: { checkpoint: ../../models/igml_p.pt }
///         decoder: { plugin: single }
///       - label: GR-ConvNet
///         plugin: grconvnet
///         params: { checkpoint: ../../plugins/policy/grconvnet/models/grconvnet.pt }
///         decoder: { plugin: quality_peaks, params: { max_grasps: 2 } }
///       - label: Template matching
///         plugin: template_match
///         decoder: { plugin: quality_peaks, params: { max_grasps: 1 } }
///         indiscriminate: false          # has no mode without support: left out of that table
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "fewgrasp/pipeline/pipeline.h"
#include "fewgrasp/plugin/registry.h"

namespace fewgrasp::evaluation {

/// One compared method: a policy, its decoder, and the label used in tables and figures.
struct ComparedPolicy {
  std::string label;
  PluginChoice policy;
  PluginChoice decoder;
  bool indiscriminate = true;  ///< also run, unadapted, on the single-object scenes
};

/// A validated compare file.
struct CompareConfig {
  std::filesystem::path file;
  std::string name;
  std::filesystem::path dataset;
  std::filesystem::path output;
  std::uint64_t seed = 0;
  std::vector<std::string> splits;
  std::vector<int> shots;
  int max_tasks = 0;
  bool figures = true;
  int single_object_scenes = 0;
  std::string single_object_pool = "test";
  std::vector<ComparedPolicy> policies;
};

/// Reads and validates `file` against the plugins' schemas; throws ValidationError listing
/// every problem (file:line, key, value, expectation) before anything runs.
CompareConfig loadCompareConfig(const std::filesystem::path& file, const plugin::Registry& registry);

}  // namespace fewgrasp::evaluation
