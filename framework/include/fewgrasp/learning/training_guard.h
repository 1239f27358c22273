#pragma once
/// @file What keeps a training run honest: divergence stops it, a resume may not silently
/// change the settings that decide the weights.
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <torch/types.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/learning/checkpoint.h"
#include "fewgrasp/plugin/params.h"

namespace fewgrasp::learning {

/// A loss or a gradient became NaN or infinite: the run stops (the CLI exits non-zero) and the
/// last checkpoint written stays the last finite one.
class TrainingDiverged : public Exception {
 public:
  using Exception::Exception;
};

/// Throws TrainingDiverged if `value` is not finite: "training diverged at step 17: the meta
/// loss is nan; last finite checkpoint: out/last.pt (step 15)". `last_checkpoint` is empty
/// when none was written yet; `what` names the quantity ("the meta loss").
void requireFiniteLoss(double value, const std::string& what, std::size_t step, const std::filesystem::path& last_checkpoint,
                       std::size_t last_checkpoint_step);
/// The same for gradients: every defined tensor of `grads` must be finite.
void requireFiniteGradients(const std::vector<torch::Tensor>& grads, std::size_t step,
                            const std::filesystem::path& last_checkpoint, std::size_t last_checkpoint_step);

/// The training parameters that decide the weights, as metadata entries "setting.<name>":
/// every parameter of `training` except the `ignored` ones (those that change only logging,
/// speed or where files are, such as progress_seconds, prefetch or the dataset's path; the
/// dataset's content is checked through its hash), plus "setting.seed".
std::map<std::string, std::string> settingsMetadata(const plugin::Params& training, std::uint64_t seed,
                                                    const std::set<std::string>& ignored);

/// Resuming from `checkpoint` (read from `file`) with metadata `now`: every key of `now` that
/// the checkpoint also holds with another value is a change. Unless `allow_changes`, throws
/// InputError naming the file and each change ("setting.meta_lr = 0.5, last.pt has 0.001");
/// with it, logs them as a warning. Keys the checkpoint lacks (older files) are not compared.
void requireUnchangedSettings(const Checkpoint& checkpoint, const std::filesystem::path& file,
                              const std::map<std::string, std::string>& now, bool allow_changes);

}  // namespace fewgrasp::learning
