#pragma once
/// @file The executor kind: a manipulation task (pick and place, upright placement, ...).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "fewgrasp/decoder/decoder.h"
#include "fewgrasp/pipeline/report.h"
#include "fewgrasp/planning/motion_planner.h"
#include "fewgrasp/plugin/plugin_api.h"
#include "fewgrasp/policy/policy.h"
#include "fewgrasp/scene/environment.h"

namespace fewgrasp {

/// What an executor gets for one episode. References are valid for the call only.
struct ExecutionContext {
  Environment& environment;
  Policy& policy;
  Decoder& decoder;
  MotionPlanner* planner = nullptr;  ///< null when the pipeline names none
  Report& report;
  std::uint64_t seed = 0;
  int episode_index = 0;
};

/// The outcome of one episode: a status, named numbers for the report, and why.
struct EpisodeResult {
  std::string episode_id;
  bool success = false;
  /// Named counts or measures summed over episodes in the report (e.g. "picked", "attempts").
  std::vector<std::pair<std::string, double>> metrics;
  std::string message;  ///< one line: what happened or why it failed
};

/// A manipulation task run once per episode. Expected failures (nothing found, no plan) are
/// reported in the EpisodeResult; exceptions are for misuse and broken input.
class Executor : public plugin::PluginBase {
 public:
  using Interface = Executor;
  ~Executor() override;
  virtual EpisodeResult run(ExecutionContext& context) = 0;
};

}  // namespace fewgrasp

namespace fewgrasp::plugin {
template <> struct KindOf<Executor> { static constexpr PluginKind value = PluginKind::Executor; };
}  // namespace fewgrasp::plugin
