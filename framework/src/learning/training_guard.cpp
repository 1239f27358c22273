#include "fewgrasp/learning/training_guard.h"

#include <cmath>
#include <sstream>

#include <spdlog/spdlog.h>

namespace fewgrasp::learning {
namespace {

[[noreturn]] void diverged(const std::string& what, std::size_t step, const std::filesystem::path& last,
                           std::size_t last_step) {
  std::ostringstream s;
  s << "training diverged at step " << step << ": " << what << "; stopped. ";
  if (last.empty()) s << "No checkpoint was written in this run";
  else s << "Last finite checkpoint: " << last.string() << " (step " << last_step << ")";
  s << ". Lower the learning rate (or grad_clip) and train again";
  throw TrainingDiverged(s.str());
}

}  // namespace

void requireFiniteLoss(double value, const std::string& what, std::size_t step, const std::filesystem::path& last,
                       std::size_t last_step) {
  if (std::isfinite(value)) return;
  std::ostringstream v;
  v << value;
  diverged(what + " is " + v.str(), step, last, last_step);
}

void requireFiniteGradients(const std::vector<torch::Tensor>& grads, std::size_t step, const std::filesystem::path& last,
                            std::size_t last_step) {
  for (std::size_t i = 0; i < grads.size(); ++i)
    if (grads[i].defined() && !torch::isfinite(grads[i]).all().item<bool>())
      diverged("the gradient of parameter " + std::to_string(i) + " holds NaN or infinite values", step, last, last_step);
}

std::map<std::string, std::string> settingsMetadata(const plugin::Params& training, std::uint64_t seed,
                                                    const std::set<std::string>& ignored) {
  std::map<std::string, std::string> out;
  for (const auto& [name, value] : training.values())
    if (!ignored.count(name)) out["setting." + name] = plugin::toString(value);
  out["setting.seed"] = std::to_string(seed);
  return out;
}

void requireUnchangedSettings(const Checkpoint& checkpoint, const std::filesystem::path& file,
                              const std::map<std::string, std::string>& now, bool allow_changes) {
  std::string changes;
  for (const auto& [key, value] : now) {
    auto it = checkpoint.metadata.find(key);
    if (it == checkpoint.metadata.end() || it->second == value) continue;
    changes += (changes.empty() ? "" : "; ") + key + " = " + value + ", " + file.filename().string() + " has " + it->second;
  }
  if (changes.empty()) return;
  if (allow_changes) {
    spdlog::warn("{}: resuming with changed settings (--allow-changes): {}", file.string(), changes);
    return;
  }
  throw InputError(file.string() + ": resuming would change training settings: " + changes +
                   "; pass --allow-changes to resume anyway, or train into another output folder");
}

}  // namespace fewgrasp::learning
