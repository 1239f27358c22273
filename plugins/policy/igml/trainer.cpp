// Meta-training of IGML (paper §III-B, eqs. 2-3) on a fewgrasp dataset's train split.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include <spdlog/spdlog.h>
#include <torch/autograd.h>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/core/progress.h"
#include "fewgrasp/core/random.h"
#include "fewgrasp/dataset/augmentation.h"
#include "fewgrasp/dataset/dataset.h"
#include "fewgrasp/evaluation/task_evaluation.h"
#include "fewgrasp/learning/checkpoint.h"
#include "fewgrasp/learning/device.h"
#include "fewgrasp/learning/distributed.h"
#include "fewgrasp/learning/loss_curve.h"
#include "fewgrasp/learning/lr_schedule.h"
#include "fewgrasp/learning/provenance.h"
#include "fewgrasp/learning/seed.h"
#include "fewgrasp/learning/tensor.h"
#include "fewgrasp/learning/training_guard.h"
#include "fewgrasp/learning/weight_average.h"
#include "igml_policy.h"
#include "step_prefetcher.h"

namespace fewgrasp::igml {
namespace {

std::optional<BranchLabel> queryBranch(const dataset::ExampleData& ex, int b) {
  const dataset::ObjectLabel* t = ex.target(b);
  if (!t || t->target_grasps.empty()) return std::nullopt;
  BranchLabel l;
  for (const auto& g : t->target_grasps) l.grasps.push_back(g.grasp);
  return l;
}

std::optional<BranchLabel> supportBranch(const dataset::ExampleData& ex, int b) {
  const auto demo = ex.demonstration(b);
  if (!demo) return std::nullopt;
  return BranchLabel{{demo->grasp}, demo->pose_known};
}

/// The tasks meta-training learns from and those validation judges (named by
/// validation_split and validation_tasks).
struct TaskChoice {
  std::vector<const dataset::Task*> train, validation;
};

TaskChoice chooseTasks(const dataset::Dataset& ds, const plugin::Params& p, const std::filesystem::path& config_file) {
  TaskChoice c;
  const auto& all_tasks = ds.tasks("train");
  // An indiscriminate task (targets: [], e.g. imported Cornell or Jacquard scenes) has no
  // demonstration to adapt to: it would train as a task whose every label is "no grasp here".
  for (const auto& t : all_tasks)
    if (t.targets[0].empty() || t.targets[1].empty())
      throw InputError(ds.root().string() + ": train/" + t.id +
                       " has no targets (an indiscriminate task, e.g. imported Cornell or Jacquard data); IGML meta-trains "
                       "on instance tasks with o1 and o2: train GR-ConvNet on such data instead");
  const int n_val = p.get<int>("validation_tasks");
  const std::string validation_split = p.get<std::string>("validation_split");
  if (validation_split.empty()) {
    if (int(all_tasks.size()) <= n_val)
      throw InputError("validation_tasks = " + std::to_string(n_val) + ": the train split has only " +
                       std::to_string(all_tasks.size()) + " tasks");
    for (std::size_t i = 0; i < all_tasks.size(); ++i)
      (int(i) < int(all_tasks.size()) - n_val ? c.train : c.validation).push_back(&all_tasks[i]);
    return c;
  }
  // Validating on another split (unseen families) is what model choice should rest on; holding
  // train tasks out as well would only take tasks from meta-training.
  if (validation_split == "train")
    throw InputError(config_file.string() + ": training.validation_split = train: validate on another split "
                     "(or leave it empty to hold out the last validation_tasks train tasks)");
  if (!ds.hasSplit(validation_split))
    throw InputError(config_file.string() + ": training.validation_split = " + validation_split + ": " +
                     p.path("dataset").string() + " has no such split");
  for (const auto& t : all_tasks) c.train.push_back(&t);
  const auto& split_tasks = ds.tasks(validation_split);
  const std::size_t n = n_val == 0 ? split_tasks.size() : std::min<std::size_t>(std::size_t(n_val), split_tasks.size());
  for (std::size_t i = 0; i < n; ++i) c.validation.push_back(&split_tasks[i]);
  return c;
}

/// The augmentation keys of the training schema, checked.
dataset::AugmentationOptions augmentationOptions(const plugin::Params& p) {
  dataset::AugmentationOptions aug;
  aug.max_translation_px = p.get<double>("max_translation_px");
  aug.max_rotation_deg = p.get<double>("max_rotation_deg");
  aug.max_zoom = p.get<double>("max_zoom");
  aug.right_angles = p.get<bool>("right_angles");
  aug.flips = p.get<bool>("flips");
  aug.max_brightness = p.get<double>("max_brightness");
  aug.max_channel_gain = p.get<double>("max_channel_gain");
  aug.permute_channels = p.get<bool>("permute_channels");
  aug.swap_probability = p.get<double>("swap_probability");
  aug.validate();
  return aug;
}

/// Sums the workers' meta-gradients, meta losses and adaptive losses in one round trip. A
/// gradient no worker defined (a parameter outside every task's graph) stays undefined, as in
/// one process, so that Adam leaves it alone; a worker without a task this step adds zeros.
void sumOverWorkers(learning::ProcessGroup& group, const std::vector<torch::Tensor>& params,
                    std::vector<torch::Tensor>& grads, double& loss_sum, double& adaptive_sum, std::size_t step) {
  std::vector<torch::Tensor> buffer;
  auto defined = torch::zeros({std::int64_t(grads.size()) + 2});
  for (std::size_t i = 0; i < grads.size(); ++i) {
    defined[std::int64_t(i)] = grads[i].defined() ? 1.0 : 0.0;
    buffer.push_back(grads[i].defined() ? grads[i] : torch::zeros_like(params[i]));
  }
  defined[std::int64_t(grads.size())] = loss_sum;
  defined[std::int64_t(grads.size()) + 1] = adaptive_sum;
  buffer.push_back(defined);
  group.allReduceSum(buffer, "meta-gradient of step " + std::to_string(step + 1));
  const torch::Tensor sums = buffer.back();
  for (std::size_t i = 0; i < grads.size(); ++i)
    grads[i] = sums[std::int64_t(i)].item<double>() > 0 ? buffer[i] : torch::Tensor();
  loss_sum = sums[std::int64_t(grads.size())].item<double>();
  adaptive_sum = sums[std::int64_t(grads.size()) + 1].item<double>();
}

}  // namespace

plugin::ParamSchema IgmlPolicy::trainingSchema() const {
  plugin::ParamSchema s;
  s.path("dataset", std::nullopt, "dataset folder (fewgrasp dataset generate); its train split is used");
  s.integer("steps", 3000, "outer (meta) steps in total").atLeast(1);
  s.integer("tasks_per_step", 1, "tasks per meta-batch").range(1, 64);
  s.integer("support_shots", 1, "support images per task in training (k_shot)").range(1, 20);
  s.integer("query_per_task", 4, "query images per task").range(1, 32);
  learning::MultiStepSchedule::declare(s, "meta_lr", 0.0015, 0.0, "Adam learning rate β of the outer loop");
  s.flag("second_order", true, "keep the graph through the inner step (false = first-order MAML)");
  s.flag("learn_inner_lr", false, "learn one inner step size per adapted tensor (Meta-SGD / MAML++), initialised to inner_lr");
  s.number("meta_kappa", 1.0, "meta loss weight of label 0 (κ)").atLeast(0);
  s.number("meta_alpha", 9.0, "meta loss weight of label 1 (α)").atLeast(0);
  s.number("meta_nu", 9.0, "meta loss weight of label -1 (ν)").atLeast(0);
  s.number("grad_clip", 10.0, "clip the meta-gradient's L2 norm to this (0 = off)").atLeast(0);
  s.integer("validation_tasks", 6,
            "without validation_split: the last train tasks, held out of meta-training and validated on their "
            "held-out examples; with it: how many of that split's tasks are validated on (0 = all)").range(0, 50);
  s.text("validation_split", std::string(""),
           "a split of the dataset to validate on instead of held-out train tasks, e.g. val_unseen (families that "
           "no training task uses); then every train task is trained on");
  s.flag("save_validated", false,
         "also write the weights judged by each validation to validated/step_N.pt, to choose a step afterwards");
  s.integer("validation_shots", 5, "support shots used by validation").range(1, 20);
  s.integer("validate_every", 250, "steps between validations (0 = only at the end)").atLeast(0);
  learning::WeightAverageOptions::declare(s);
  s.integer("checkpoint_every", 100, "steps between resumable checkpoints (last.pt)").atLeast(1);
  s.integer("log_every", 10, "steps per loss-curve row").atLeast(1);
  s.integer("progress_seconds", 10, "seconds between progress lines").atLeast(1);
  s.flag("prefetch", true,
         "load and augment the next step's images on a second thread while this step trains (same result, "
         "about half the time per step when a core is free)");
  s.path("init_checkpoint", std::string(""), "start from these weights instead of a fresh initialisation (e.g. IGML-PN from IGML-P)");
  s.flag("augment", true, "augment training images (paper §IV-A)");
  s.number("max_translation_px", 40.0, "augmentation: uniform shift in [-t, t] px").atLeast(0);
  s.number("max_rotation_deg", 20.0, "augmentation: small rotation in [-r, r] degrees").range(0, 180);
  s.number("max_zoom", 0.0, "augmentation: zoom in [1 - z, 1 + z]").range(0, 0.5);
  s.flag("right_angles", true, "augmentation: random 0/90/180/270 degree turns");
  s.flag("flips", true, "augmentation: horizontal and vertical flips");
  s.number("max_brightness", 0.2, "augmentation: brightness factor in [1 - b, 1 + b]").range(0, 1);
  s.number("max_channel_gain", 0.1, "augmentation: per-channel gain in [1 - g, 1 + g]").range(0, 1);
  s.flag("permute_channels", true, "augmentation: random RGB channel permutation");
  s.number("swap_probability", 0.5, "augmentation: probability of exchanging o1 and o2").range(0, 1);
  return s;
}

TrainingSummary IgmlPolicy::train(const TrainingRequest& request) {
  const plugin::Params& p = request.params;
  const auto start_time = std::chrono::steady_clock::now();
  learning::setTorchThreads(request.threads);
  learning::seedTorch(request.seed);
  // Several processes (fewgrasp train --nproc N, torchrun, Slurm): each makes and trains a share
  // of every meta-batch's tasks, the meta-gradients are summed, rank 0 writes (docs/igml.md).
  const auto env = learning::DistributedEnvironment::fromEnvironment();
  device_ = learning::deviceForLocalRank(device_, env.local_rank);
  const auto group = learning::ProcessGroup::join(
      env, std::chrono::milliseconds(std::int64_t(1000 * request.distributed_timeout_s)),
      learning::parseCommunicationBackend(request.distributed_backend, "--dist-backend"), device_);
  const bool writer = group->rank() == 0;

  const dataset::Dataset ds = dataset::Dataset::open(p.path("dataset"));
  if (!ds.hasSplit("train")) throw InputError(p.path("dataset").string() + ": dataset has no train split");
  const TaskChoice tasks = chooseTasks(ds, p, request.config_file);
  const std::vector<const dataset::Task*>& train_tasks = tasks.train;
  const std::vector<const dataset::Task*>& val_tasks = tasks.validation;
  const int k_shot = p.get<int>("support_shots"), n_query = p.get<int>("query_per_task");
  for (const dataset::Task* t : train_tasks)
    if (int(t->training.size()) < k_shot + n_query)
      throw InputError(t->id + ": " + std::to_string(t->training.size()) + " training examples, but support_shots + query_per_task = " +
                       std::to_string(k_shot + n_query));

  dataset::AugmentationOptions aug = augmentationOptions(p);
  const bool augment = p.get<bool>("augment");
  // Exchanging o1 and o2 and permuting colour channels change which object the task is
  // about and what it looks like, so they are drawn once per task and applied to its support
  // and query images alike; drawn per image they would make support and query disagree on
  // the target (the task becomes unlearnable). Geometry and brightness vary per image.
  const double swap_probability = aug.swap_probability;
  const bool permute_channels = aug.permute_channels;
  aug.swap_probability = 0.0;
  aug.permute_channels = false;
  const dataset::Augmenter augmenter(aug);

  const std::size_t total_steps = std::size_t(p.get<std::int64_t>("steps"));
  const bool second_order = p.get<bool>("second_order");
  const LossWeights meta_loss{p.get<double>("meta_kappa"), p.get<double>("meta_alpha"), p.get<double>("meta_nu")};
  const double grad_clip = p.get<double>("grad_clip");
  const auto out = request.output_dir;
  std::filesystem::create_directories(out);
  const auto last_path = out / "last.pt", final_path = out / "final.pt";
  const auto csv_path = out / "loss.csv", png_path = out / "loss.png";

  // Metadata recorded in every checkpoint.
  std::map<std::string, std::string> meta = checkpointSignature();
  meta["variant"] = variant_ == Variant::P ? "igml_p" : "igml_pn";
  meta["adapt"] = inner_.scope == AdaptScope::All ? "all" : "head";
  meta["inner_steps"] = std::to_string(inner_.steps);
  meta["inner_lr"] = std::to_string(inner_.lr);
  meta["adaptive_loss"] = std::to_string(inner_.loss.kappa) + "," + std::to_string(inner_.loss.alpha) + "," +
                          std::to_string(inner_.loss.nu);
  meta["second_order"] = second_order ? "true" : "false";
  for (const auto& [key, value] : learning::trainingProvenance(request, ds)) meta[key] = value;
  // What a resume must not change silently: the recorded settings that decide the weights
  // (older last.pt files lack the "setting." entries; the others they have).
  std::map<std::string, std::string> resume_keys =
      learning::settingsMetadata(p, request.seed, {"dataset", "init_checkpoint", "progress_seconds", "prefetch",
                                                   "log_every", "validate_every", "checkpoint_every",
                                                   "validation_split", "save_validated"});
  meta.insert(resume_keys.begin(), resume_keys.end());
  for (const char* k : {"variant", "adapt", "inner_steps", "inner_lr", "adaptive_loss", "second_order", "seed", "dataset_hash"})
    resume_keys[k] = meta[k];

  // Parameters θ (and learned rates) start fresh, from init_checkpoint, or from last.pt.
  theta_ = net_->initialWeights();
  for (auto& t : theta_) t = t.to(device_);
  const auto idx = adaptedIndices(*net_, inner_.scope);
  rates_.clear();
  if (p.get<bool>("learn_inner_lr"))
    for (std::size_t k = 0; k < idx.size(); ++k) rates_.push_back(torch::full({}, inner_.lr, torch::TensorOptions(torch::kFloat32).device(device_)));
  const auto init = p.path("init_checkpoint");
  if (!init.empty()) {
    const auto c = learning::loadCheckpoint(init);
    learning::requireMetadata(c, init, checkpointSignature());
    auto named = net_->named(theta_);
    learning::copyTensorsInto(c, init, named, {"adam.", "inner_rate.", "average."});
    if (!rates_.empty() && c.has("inner_rate.0"))
      for (std::size_t k = 0; k < rates_.size(); ++k)
        rates_[k] = c.tensor("inner_rate." + std::to_string(k), init).to(device_, false, /*copy=*/true);
    spdlog::info("starting from the weights of {}", init.string());
  }
  const auto meta_lr = learning::MultiStepSchedule::read(p, "meta_lr", request.config_file.string());
  Adam adam(meta_lr.base);
  std::vector<torch::Tensor> params = theta_;
  params.insert(params.end(), rates_.begin(), rates_.end());
  adam.initialise(params);
  learning::LossCurve curve({"meta_loss", "adaptive_loss", "validation_success"});
  const auto averaging = learning::WeightAverageOptions::read(p);
  if (averaging.from >= std::int64_t(total_steps))
    throw InputError(request.config_file.string() + ": training.average_from = " + std::to_string(averaging.from) +
                     " must be below training.steps = " + std::to_string(total_steps) + " (or -1 for no averaging)");
  learning::WeightAverage average;
  std::size_t step = 0;
  if (request.resume && std::filesystem::exists(last_path)) {
    const auto c = learning::loadCheckpoint(last_path);
    learning::requireMetadata(c, last_path, checkpointSignature());
    learning::requireUnchangedSettings(c, last_path, resume_keys, request.allow_changes);
    learning::NamedTensors named;
    for (std::size_t i = 0; i < params.size(); ++i) {
      named.emplace_back(i < theta_.size() ? net_->params()[i].name : "inner_rate." + std::to_string(i - theta_.size()),
                         params[i]);
      named.emplace_back("adam.m." + std::to_string(i), adam.m()[i]);
      named.emplace_back("adam.v." + std::to_string(i), adam.v()[i]);
    }
    learning::copyTensorsInto(c, last_path, named, {"average."});
    step = std::stoull(c.meta("step", "0"));
    // The mean so far travels in last.pt, so a resumed run averages the same snapshots.
    const std::int64_t averaged = std::stoll(c.meta("average_count", "0"));
    if (averaging.enabled() && averaged > 0) {
      std::vector<torch::Tensor> mean;
      for (std::size_t i = 0; i < params.size(); ++i)
        mean.push_back(c.tensor("average." + std::to_string(i), last_path).to(device_, false, /*copy=*/true));
      average.restore(std::move(mean), averaged);
    }
    adam.setSteps(std::stoll(c.meta("adam_step", "0")));
    if (std::filesystem::exists(csv_path)) {
      curve = learning::LossCurve::readCsv(csv_path);
      curve.truncateAfter(double(step));
    }
    spdlog::info("resuming from {} at step {}", last_path.string(), step);
  }
  if (group->size() > 1) {
    // Every worker resumed from last.pt of the same output folder; one that read another (or
    // none: no shared file system) would train from other weights. Then all start from rank 0's.
    std::vector<torch::Tensor> at_step{torch::full({1}, double(step))};
    group->broadcast(at_step, "resume step");
    if (std::size_t(at_step[0].item<double>()) != step)
      throw InputError(out.string() + ": rank " + std::to_string(group->rank()) + " resumes at step " + std::to_string(step) +
                       " but rank 0 at step " + std::to_string(std::size_t(at_step[0].item<double>())) +
                       ": every worker must see the same output folder (a shared file system)");
    std::vector<torch::Tensor> state = params;
    state.insert(state.end(), adam.m().begin(), adam.m().end());
    state.insert(state.end(), adam.v().begin(), adam.v().end());
    group->broadcast(state, "weights and optimiser state");
  }
  for (auto& t : params) t.requires_grad_(true);
  // Points θ and the rates at weights laid out as `params` (params itself, or the running mean).
  auto useWeights = [&](const std::vector<torch::Tensor>& w) {
    for (std::size_t i = 0; i < theta_.size(); ++i) theta_[i] = w[i];
    for (std::size_t k = 0; k < rates_.size(); ++k) rates_[k] = w[theta_.size() + k];
  };
  auto syncFromParams = [&] { useWeights(params); };
  syncFromParams();

  // last.pt (with_optimiser) holds the current weights, the optimiser and the running mean;
  // final.pt holds `weights` alone: the mean when averaging, else the current weights.
  auto saveCheckpoint = [&](const std::filesystem::path& path, bool with_optimiser, const std::vector<torch::Tensor>& weights) {
    learning::Checkpoint c;
    c.metadata = meta;
    c.metadata["step"] = std::to_string(step);
    c.metadata["adam_step"] = std::to_string(adam.steps());
    c.metadata["elapsed_s"] = std::to_string(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count());
    const std::vector<torch::Tensor> theta(weights.begin(), weights.begin() + std::ptrdiff_t(theta_.size()));
    c.tensors = net_->named(theta);
    for (std::size_t k = 0; k < rates_.size(); ++k)
      c.tensors.emplace_back("inner_rate." + std::to_string(k), weights[theta_.size() + k]);
    if (with_optimiser) {
      for (std::size_t i = 0; i < params.size(); ++i) {
        c.tensors.emplace_back("adam.m." + std::to_string(i), adam.m()[i]);
        c.tensors.emplace_back("adam.v." + std::to_string(i), adam.v()[i]);
      }
      c.metadata["average_count"] = std::to_string(average.count());
      for (std::size_t i = 0; i < average.mean().size(); ++i)
        c.tensors.emplace_back("average." + std::to_string(i), average.mean()[i]);
    } else if (average.count() > 0) {
      c.metadata["averaged_from_step"] = std::to_string(averaging.from);
      c.metadata["averaged_snapshots"] = std::to_string(average.count());
    }
    learning::saveCheckpoint(path, c);
  };

  auto validate = [&]() -> double {
    if (val_tasks.empty()) return std::numeric_limits<double>::quiet_NaN();
    int ok = 0, n = 0;
    for (std::size_t i = 0; i < val_tasks.size(); ++i) {
      if (int(i % std::size_t(group->size())) != group->rank()) continue;  // each worker judges its share
      const dataset::Task* t = val_tasks[i];
      const auto r = evaluation::evaluateTask(*this, *t, std::min<int>(p.get<int>("validation_shots"), int(t->support.size())),
                                              ds.camera());
      ok += r.successes();
      n += int(r.examples.size());
    }
    reset();
    std::vector<torch::Tensor> counts{torch::tensor({double(ok), double(n)})};
    group->allReduceSum(counts, "validation counts");
    ok = int(counts[0][0].item<double>());
    n = int(counts[0][1].item<double>());
    return n ? double(ok) / n : std::numeric_limits<double>::quiet_NaN();
  };

  auto makeBatch = [&](const dataset::Task& task, Rng& rng) {
    const auto order = rng.permutation(task.training.size());
    const bool swap = augment && rng.bernoulli(swap_probability);
    cv::Vec3i channels(0, 1, 2);
    if (augment && permute_channels) {
      const auto pc = rng.permutation(3);
      channels = cv::Vec3i(int(pc[0]), int(pc[1]), int(pc[2]));
    }
    std::vector<torch::Tensor> sx, sy, qx, qy;
    for (int i = 0; i < k_shot + n_query; ++i) {
      dataset::ExampleData ex = task.training[order[i]].load(ds.camera());
      // The labels come from the targets alone (their grasps and, in the augmenter's check that
      // a grasp stays on its object, their masks): warping the distractors' masks is wasted work.
      for (auto& object : ex.objects)
        if (object.branch < 0) object.mask.release();
      if (augment) {
        ex = augmenter.apply(ex, rng);
        if (swap) dataset::swapTargets(ex);
        if (channels != cv::Vec3i(0, 1, 2)) dataset::adjustColour(ex.image.rgb, 1.0, cv::Vec3d(1, 1, 1), channels);
      }
      const bool support = i < k_shot;
      std::vector<std::optional<BranchLabel>> branches(net_->config().branches);
      for (int b = 0; b < net_->config().branches; ++b) branches[b] = support ? supportBranch(ex, b) : queryBranch(ex, b);
      torch::Tensor y = makeLabels(branches, cv::Size(ex.image.width(), ex.image.height()), labels_);
      torch::Tensor x = learning::imageToTensor(ex.image, input_);
      (support ? sx : qx).push_back(x);
      (support ? sy : qy).push_back(y);
    }
    return Batch{torch::stack(sx).to(device_), torch::stack(sy).to(device_), torch::stack(qx).to(device_),
                 torch::stack(qy).to(device_)};
  };

  const Rng base_rng(request.seed);
  const int tasks_per_step = p.get<int>("tasks_per_step");
  // A step's batches depend only on the step number (a per-step random stream), so they can be
  // made ahead of time on another thread without changing what is trained: resuming, and
  // prefetch on or off, reproduce the same batches.
  auto loadStep = [&, tasks_per_step](std::size_t s) {
    const auto t0 = std::chrono::steady_clock::now();
    StepBatches out;
    for (int t = 0; t < tasks_per_step; ++t) {
      // Each task of the meta-batch draws from its own stream (task 0 from the step's, as single-
      // task runs always did), so a worker makes its share without making the others' first.
      Rng rng = t == 0 ? base_rng.fork(s) : base_rng.fork(s).fork(std::uint64_t(t));
      if (t % group->size() != group->rank()) continue;
      const dataset::Task& task = *train_tasks[std::size_t(rng.integer(0, std::int64_t(train_tasks.size()) - 1))];
      out.tasks.push_back(makeBatch(task, rng));
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  const bool prefetch = p.get<bool>("prefetch");
  const std::size_t steps_this_run =
      request.max_steps ? std::min(total_steps, step + request.max_steps) : total_steps;
  spdlog::info("meta-training {} ({} backbone, {} parameters, {} in the head) for steps {}..{} on {} tasks, validating on {}",
               meta["variant"], net_->config().backbone, net_->parameterCount(), net_->parameterCount(true), step,
               steps_this_run, train_tasks.size(), val_tasks.size());
  Progress progress("meta-training", steps_this_run - step,
                    std::chrono::milliseconds(1000 * p.get<std::int64_t>("progress_seconds")));
  const std::size_t first_step = step;
  double meta_sum = 0, adapt_sum = 0;
  double data_seconds = 0;  // loading + augmenting, on the worker thread when prefetching
  int window = 0;
  double last_val = std::numeric_limits<double>::quiet_NaN(), last_meta = 0, last_adapt = 0;
  const int log_every = p.get<int>("log_every"), validate_every = p.get<int>("validate_every");
  const int checkpoint_every = p.get<int>("checkpoint_every");
  const auto loop_start = std::chrono::steady_clock::now();
  double wait_seconds = 0;  // time the network waited for prefetched images
  std::size_t saved_step = step;  // step of the last checkpoint on disk (the resumed one, if any)
  std::filesystem::path saved_path = step > 0 ? last_path : std::filesystem::path();
  StepPrefetcher loader(loadStep, prefetch);
  if (step < steps_this_run) loader.request(step);
  while (step < steps_this_run) {
    const auto w0 = std::chrono::steady_clock::now();
    const StepBatches batches = loader.take();
    wait_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    data_seconds += batches.seconds;
    if (step + 1 < steps_this_run) loader.request(step + 1);
    torch::Tensor loss;
    double adaptive = 0;
    for (const Batch& b : batches.tasks) {
      TaskLoss tl = taskLoss(*net_, theta_, b.sx, b.sy, b.qx, b.qy, inner_, meta_loss, second_order, rates_);
      loss = loss.defined() ? loss + tl.meta_loss : tl.meta_loss;
      adaptive += tl.adaptive_loss;
    }
    std::vector<torch::Tensor> grads =
        loss.defined() ? torch::autograd::grad({loss}, params, {}, false, false, /*allow_unused=*/true)
                       : std::vector<torch::Tensor>(params.size());
    double loss_sum = loss.defined() ? loss.item<double>() : 0.0;
    if (group->size() > 1) sumOverWorkers(*group, params, grads, loss_sum, adaptive, step);
    // Stop before a non-finite value reaches the weights: last.pt keeps the last finite step.
    // Checked on the sums, so that every worker sees the same values and stops at the same step.
    learning::requireFiniteLoss(loss_sum, "the meta loss", step + 1, saved_path, saved_step);
    learning::requireFiniteLoss(adaptive, "the adaptive loss", step + 1, saved_path, saved_step);
    learning::requireFiniteGradients(grads, step + 1, saved_path, saved_step);
    clipGradients(grads, grad_clip);
    adam.setLearningRate(meta_lr.at(step));
    adam.step(params, grads);
    ++step;
    if (averaging.takes(step)) average.add(params);
    const double tasks = tasks_per_step;
    meta_sum += loss_sum / tasks;
    adapt_sum += adaptive / tasks;
    ++window;
    if (step % log_every == 0 || step == steps_this_run) {
      last_meta = meta_sum / window;
      last_adapt = adapt_sum / window;
      curve.add(double(step), {last_meta, last_adapt, std::numeric_limits<double>::quiet_NaN()});
      meta_sum = adapt_sum = 0;
      window = 0;
    }
    if ((validate_every > 0 && step % validate_every == 0) || step == steps_this_run) {
      // The last validation judges what final.pt will hold: the mean, when averaging.
      const bool judge_mean = step == total_steps && average.count() > 0;
      if (judge_mean) useWeights(average.mean());
      last_val = validate();
      if (writer && p.get<bool>("save_validated")) {
        std::filesystem::create_directories(out / "validated");
        saveCheckpoint(out / "validated" / ("step_" + std::to_string(step) + ".pt"), false,
                       judge_mean ? average.mean() : params);
      }
      if (judge_mean) syncFromParams();
      curve.add(double(step), {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(), last_val});
      spdlog::info("step {}: validation success {:.1f}% on {} held-out tasks", step, 100.0 * last_val, val_tasks.size());
    }
    if (writer && (step % checkpoint_every == 0 || step == steps_this_run)) {
      saveCheckpoint(last_path, true, params);
      saved_step = step;
      saved_path = last_path;
      curve.writeCsv(csv_path);
      curve.writePng(png_path, meta["variant"] + " meta-training");
    }
    char extra[160];
    // Until this run's first validation there is no success to show ("val -", not "nan%").
    if (std::isnan(last_val))
      std::snprintf(extra, sizeof extra, "meta %.4f adaptive %.4f val -", last_meta, last_adapt);
    else
      std::snprintf(extra, sizeof extra, "meta %.4f adaptive %.4f val %.1f%%", last_meta, last_adapt, 100.0 * last_val);
    if (writer) progress.update(step - first_step, extra);
  }
  if (writer) progress.finish();
  // Without prefetch the wait is the loading itself; with it, the part of the loading that the
  // network did not hide.
  const double compute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count() - wait_seconds;
  if (step > first_step) {
    const double n = double(step - first_step);
    spdlog::info("per step: {:.0f} ms loading and augmenting ({}), {:.0f} ms waiting for images, {:.0f} ms network and validation",
                 1000.0 * data_seconds / n, prefetch ? "on a second thread" : "in line", 1000.0 * wait_seconds / n,
                 1000.0 * compute_seconds / n);
    if (group->size() > 1)
      spdlog::info("rank {} of {}: {:.1f} ms a step in collectives (summing the meta-gradient, waiting for the others)",
                   group->rank(), group->size(), 1000.0 * group->communicationSeconds() / n);
  }
  TrainingSummary s;
  s.steps = step;
  if (step >= total_steps) {
    if (writer) saveCheckpoint(final_path, false, average.count() > 0 ? average.mean() : params);
    s.final_checkpoint = final_path;
  } else {
    s.final_checkpoint = last_path;
  }
  s.loss_csv = csv_path;
  s.loss_png = png_path;
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  char msg[200];
  // A resume with no step left validates nothing: say so rather than print "nan%".
  if (std::isnan(last_val))
    std::snprintf(msg, sizeof msg, "%zu/%zu steps; no validation in this run (%zu step(s) trained)", step, total_steps,
                  step - first_step);
  else
    std::snprintf(msg, sizeof msg, "%zu/%zu steps; validation success %.1f%% on %zu held-out tasks", step, total_steps,
                  100.0 * last_val, val_tasks.size());
  s.message = msg;
  if (step >= total_steps && average.count() > 0)
    s.message += "; final.pt is the mean of " + std::to_string(average.count()) + " snapshots from step " +
                 std::to_string(averaging.from);
  reset();
  return s;
}

}  // namespace fewgrasp::igml
