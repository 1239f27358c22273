#pragma once
/// @file Torch-free interface of policies that `fewgrasp train` can train.
///
/// `fewgrasp train CONFIG` creates the policy named in CONFIG through the registry, finds
/// this interface by dynamic_cast, validates CONFIG's `training:` map against
/// trainingSchema() (so errors carry file:line, key, value and expectation), then calls
/// train(). The CLI never links torch; the plugin does the work.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "fewgrasp/plugin/params.h"

namespace fewgrasp {

/// Everything a training run is told by the command line and the config file.
struct TrainingRequest {
  plugin::Params params;               ///< validated against trainingSchema()
  std::filesystem::path config_file;   ///< the YAML file (recorded in checkpoints)
  std::string config_text;             ///< its full text (recorded in checkpoints)
  std::filesystem::path output_dir;    ///< checkpoints, loss curves, logs go here
  std::uint64_t seed = 0;              ///< fixes initialisation and task sampling
  int threads = 1;                     ///< torch intra-op threads
  bool resume = false;                 ///< continue from output_dir/last.pt if present
  /// Resume even if a setting that decides the weights differs from last.pt's (else an error).
  bool allow_changes = false;
  /// Optional cap on outer steps for this invocation (0 = as configured); for smoke runs.
  std::size_t max_steps = 0;
  /// Multi-process runs (RANK, WORLD_SIZE, ... in the environment): how long a worker waits for
  /// the others at the rendezvous and in each collective before it stops with an error.
  double distributed_timeout_s = 300;
  /// Which c10d backend sums over the workers: "auto" (NCCL for a GPU device where it is built
  /// in, else Gloo), "gloo" or "nccl" (learning/distributed.h).
  std::string distributed_backend = "auto";
};

/// What a finished (or stopped) training run produced.
struct TrainingSummary {
  std::filesystem::path final_checkpoint;
  std::filesystem::path loss_csv, loss_png;
  std::size_t steps = 0;        ///< outer steps completed in total (resumed ones included)
  double seconds = 0;           ///< wall time of this invocation
  std::string message;          ///< one line for the person, e.g. final validation success
};

/// A policy that can be (meta-)trained by `fewgrasp train`.
class TrainablePolicy {
 public:
  virtual ~TrainablePolicy();
  /// The keys allowed in the config's `training:` map, with defaults, ranges and docs.
  virtual plugin::ParamSchema trainingSchema() const = 0;
  /// Runs training; throws InputError for bad data, UsageError for misuse.
  virtual TrainingSummary train(const TrainingRequest& request) = 0;
};

}  // namespace fewgrasp
