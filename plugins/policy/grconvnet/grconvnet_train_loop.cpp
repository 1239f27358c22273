// GrConvNetPolicy::train: the training loop behind `fewgrasp train` for GR-ConvNet.
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include <spdlog/spdlog.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/core/progress.h"
#include "fewgrasp/core/random.h"
#include "fewgrasp/dataset/augmentation.h"
#include "fewgrasp/learning/device.h"
#include "fewgrasp/learning/distributed.h"
#include "fewgrasp/learning/loss_curve.h"
#include "fewgrasp/learning/seed.h"
#include "fewgrasp/learning/training_guard.h"
#include "grconvnet_policy.h"
#include "grconvnet_training.h"

namespace fewgrasp::grconvnet {

plugin::ParamSchema GrConvNetPolicy::trainingSchema() const { return TrainOptions::schema(); }

namespace {

std::string fmt(double v, int precision = 4) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

// Adam's state as named tensors, so that it travels in the same checkpoint as the weights.
learning::NamedTensors adamState(torch::optim::Adam& adam, GrConvNetPolicy& policy, bool create) {
  learning::NamedTensors out;
  auto& states = adam.state();
  for (const auto& p : policy.network()->named_parameters()) {
    void* key = p.value().unsafeGetTensorImpl();
    auto it = states.find(c10::guts::to_string(key));
    if (it == states.end()) {
      if (!create) continue;
      auto st = std::make_unique<torch::optim::AdamParamState>();
      st->step(0);
      st->exp_avg(torch::zeros_like(p.value()));
      st->exp_avg_sq(torch::zeros_like(p.value()));
      it = states.emplace(c10::guts::to_string(key), std::move(st)).first;
    }
    auto& st = static_cast<torch::optim::AdamParamState&>(*it->second);
    out.emplace_back("adam.m." + p.key(), st.exp_avg());
    out.emplace_back("adam.v." + p.key(), st.exp_avg_sq());
  }
  return out;
}

/// The rows [first, first + count) of a batch of `batch` images that worker `rank` of `size`
/// takes: contiguous shares differing by at most one image.
struct BatchShare {
  int first = 0, count = 0;
  BatchShare(int batch, int rank, int size)
      : first(int(std::int64_t(batch) * rank / size)), count(int(std::int64_t(batch) * (rank + 1) / size) - first) {}
};

/// Leaves the network's distributed batch norm and seeded dropout switched on for the run only.
struct DataParallelScope {
  Network& net;
  ~DataParallelScope() {
    net->setBatchStatisticsGroup(nullptr);
    net->setDropoutSeeds({});
  }
};

}  // namespace

TrainingSummary GrConvNetPolicy::train(const TrainingRequest& request) {
  const TrainOptions o = TrainOptions::from(request.params, request.config_file.string());
  learning::setTorchThreads(request.threads);
  const auto start = std::chrono::steady_clock::now();
  // Several processes (fewgrasp train --nproc N, torchrun, Slurm): each loads and trains a share
  // of every batch's images, the batch norms use the whole batch's statistics, the gradients are
  // summed, rank 0 writes (docs/baselines.md, "Several processes").
  const auto env = learning::DistributedEnvironment::fromEnvironment();
  const torch::Device device = learning::deviceForLocalRank(device_, env.local_rank);
  if (device != device_) {
    device_ = device;
    net_->to(device_);
  }
  const auto group = learning::ProcessGroup::join(
      env, std::chrono::milliseconds(std::int64_t(1000 * request.distributed_timeout_s)),
      learning::parseCommunicationBackend(request.distributed_backend, "--dist-backend"), device_);
  const bool writer = group->rank() == 0;
  if (o.batch_size < group->size())
    throw InputError(request.config_file.string() + ": training.batch_size = " + std::to_string(o.batch_size) +
                     " with " + std::to_string(group->size()) +
                     " workers: expected at least one image per worker (batch_size >= the number of workers)");
  const BatchShare share(o.batch_size, group->rank(), group->size());
  net_->setBatchStatisticsGroup(group.get());
  const DataParallelScope scope{net_};
  const dataset::Dataset data = dataset::Dataset::open(o.dataset);

  std::vector<const dataset::Example*> pool, validation_pool;
  for (const dataset::Task& t : data.tasks(o.split)) {
    for (const dataset::Example& e : t.training) pool.push_back(&e);
    for (const dataset::Example& e : t.held_out) validation_pool.push_back(&e);
  }
  if (pool.empty())
    throw InputError(o.dataset.string() + ": split '" + o.split + "' has no training examples");

  // Validation: a fixed, seeded subset of the held-out examples, loaded once.
  Rng val_rng = Rng(request.seed).fork(2);
  std::vector<dataset::ExampleData> validation;
  {
    const auto order = val_rng.permutation(validation_pool.size());
    for (std::size_t i = 0; i < order.size() && int(validation.size()) < o.validation_examples; ++i)
      validation.push_back(validation_pool[order[i]]->load(data.camera()));
  }

  const bool with_good = o.labels == "good";
  if (with_good) {
    // A dataset written before good grasps were labelled would silently train on the
    // designated points alone: say so instead.
    bool any = false;
    for (const dataset::ExampleData& e : validation)
      for (const dataset::ObjectLabel& ob : e.objects) any = any || !ob.good_grasps.empty();
    if (!any && !validation.empty())
      throw InputError(request.config_file.string() + ": training.labels = good, but the held-out examples of " +
                       o.dataset.string() + " have no good_grasps; expected a dataset generated with them "
                       "(regenerate it) or labels: designated");
  }

  std::filesystem::create_directories(request.output_dir);
  const auto last = request.output_dir / "last.pt";
  const auto final_file = request.output_dir / "final.pt";
  const auto loss_csv = request.output_dir / "loss.csv", loss_png = request.output_dir / "loss.png";

  torch::optim::Adam adam(net_->parameters(), torch::optim::AdamOptions(o.learning_rate.base));
  learning::LossCurve curve({"train_loss", "validation_success"});
  std::size_t step = 0;
  // The settings that decide the weights, recorded in each checkpoint; a resume may not change
  // them silently (older last.pt files lack them and are not compared).
  const std::map<std::string, std::string> settings = learning::settingsMetadata(
      request.params, request.seed, {"dataset", "checkpoint_every", "validate_every", "time_limit_minutes"});
  if (request.resume && std::filesystem::exists(last)) {
    const learning::Checkpoint c = loadCheckpoint(last);
    learning::requireUnchangedSettings(c, last, settings, request.allow_changes);
    step = std::stoul(c.meta("step", "0"));
    learning::NamedTensors state = adamState(adam, *this, true);
    for (auto& [name, t] : state) {
      torch::NoGradGuard g;
      t.copy_(c.tensor(name, last));
    }
    for (auto& [k, st] : adam.state()) static_cast<torch::optim::AdamParamState&>(*st).step(int64_t(step));
    if (std::filesystem::exists(loss_csv)) {
      curve = learning::LossCurve::readCsv(loss_csv);
      curve.truncateAfter(double(step));
    }
    spdlog::info("grconvnet: resumed from {} at step {}", last.string(), step);
  }
  if (group->size() > 1) {
    // Every worker resumed from last.pt of the same output folder; one that read another (or
    // none: no shared file system) would train from other weights. Then all take rank 0's
    // weights, batch norm statistics and Adam moments.
    std::vector<torch::Tensor> at_step{torch::full({1}, double(step))};
    group->broadcast(at_step, "resume step");
    if (std::size_t(at_step[0].item<double>()) != step)
      throw InputError(request.output_dir.string() + ": rank " + std::to_string(group->rank()) + " resumes at step " +
                       std::to_string(step) + " but rank 0 at step " +
                       std::to_string(std::size_t(at_step[0].item<double>())) +
                       ": every worker must see the same output folder (a shared file system)");
    std::vector<torch::Tensor> state;
    for (auto& [name, t] : stateTensors()) state.push_back(t);
    for (auto& [name, t] : adamState(adam, *this, true)) state.push_back(t);
    group->broadcast(state, "weights and optimiser state");
    if (step > 0)
      for (auto& [k, st] : adam.state()) static_cast<torch::optim::AdamParamState&>(*st).step(int64_t(step));
  }

  const dataset::Augmenter augmenter{dataset::AugmentationOptions{}};
  TargetOptions targets;
  targets.size = input_size_;
  targets.width_scale_px = width_scale_px_;
  targets.jaw_fraction = o.jaw_fraction;

  std::map<std::string, std::string> meta = {
      {"config_file", request.config_file.string()}, {"config", request.config_text},
      {"dataset", o.dataset.string()}, {"dataset_seed", std::to_string(data.info().seed)},
      {"dataset_name", data.info().name}, {"seed", std::to_string(request.seed)},
      {"split", o.split}, {"batch_size", std::to_string(o.batch_size)},
      {"learning_rate", fmt(o.learning_rate.base)}};  // the schedule is in the config text
  meta.insert(settings.begin(), settings.end());
  std::size_t saved_step = step;  // step of the last checkpoint on disk
  std::filesystem::path saved_path = step > 0 ? last : std::filesystem::path();
  const auto save = [&](const std::filesystem::path& file, bool with_optimiser) {
    if (!writer) return;
    meta["step"] = std::to_string(step);
    // Adam's moments travel in last.pt so that resume continues the optimiser; final.pt is
    // what ships, so it holds the weights only (a third of the size).
    saveCheckpoint(file, meta, with_optimiser ? adamState(adam, *this, false) : learning::NamedTensors{});
    curve.writeCsv(loss_csv);
    if (curve.size() > 1) curve.writePng(loss_png, "GR-ConvNet training", true);
  };

  const std::size_t target_steps = std::size_t(o.steps);
  const std::size_t this_run = request.max_steps ? std::min(target_steps - std::min(step, target_steps),
                                                            request.max_steps)
                                                 : target_steps - std::min(step, target_steps);
  // Validation is shared out too: example i to worker i mod N, the successes summed.
  std::vector<dataset::ExampleData> my_validation;
  for (std::size_t i = 0; i < validation.size(); ++i)
    if (int(i % std::size_t(group->size())) == group->rank()) my_validation.push_back(validation[i]);
  const auto validate = [&] {
    const double mine = indiscriminateSuccess(*this, my_validation, with_good);
    std::vector<torch::Tensor> counts{torch::tensor({mine * double(my_validation.size()), double(validation.size())})};
    group->allReduceSum(counts, "validation counts at step " + std::to_string(step));
    return validation.empty() ? 0.0 : counts[0][0].item<double>() / double(validation.size());
  };

  const std::size_t first_step = step;
  Progress progress("grconvnet train", this_run);
  double running = std::numeric_limits<double>::quiet_NaN();
  std::string last_message;
  const auto loop_start = std::chrono::steady_clock::now();
  for (std::size_t done = 0; done < this_run; ++done) {
    const double minutes = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / 60;
    // Every worker stops at the same step: rank 0's clock decides.
    std::vector<torch::Tensor> out_of_time{torch::full({1}, o.time_limit_minutes > 0 && minutes >= o.time_limit_minutes ? 1.0 : 0.0)};
    if (o.time_limit_minutes > 0) group->broadcast(out_of_time, "time limit check of step " + std::to_string(step + 1));
    if (out_of_time[0].item<double>() > 0) {
      spdlog::info("grconvnet: time limit of {} min reached at step {}", o.time_limit_minutes, step);
      break;
    }
    // The examples of a step depend only on the seed, the step number and their place in the
    // batch (each its own random stream, the first the step's), so resuming continues the same
    // sequence and a worker makes its share of the batch alone.
    const Rng step_rng = Rng(request.seed).fork(1000 + step);
    const Rng dropout_rng = Rng(request.seed).fork(3).fork(step);
    std::vector<dataset::ExampleData> batch;
    std::vector<std::uint64_t> dropout_seeds;
    for (int i = share.first; i < share.first + share.count; ++i) {
      Rng rng = i == 0 ? step_rng : step_rng.fork(std::uint64_t(i));
      dataset::ExampleData e = pool[std::size_t(rng.integer(0, std::int64_t(pool.size()) - 1))]->load(data.camera());
      batch.push_back(o.augment ? augmenter.apply(e, rng) : std::move(e));
      dropout_seeds.push_back(dropout_rng.fork(std::uint64_t(i)).next());
    }
    const Batch b = makeBatch(batch, input_size_, targets, with_good);
    net_->train();
    net_->setDropoutSeeds(dropout_seeds);
    for (auto& param_group : adam.param_groups())
      static_cast<torch::optim::AdamOptions&>(param_group.options()).lr(o.learning_rate.at(step));
    adam.zero_grad();
    // The loss is a mean over the batch's pixels: this worker's mean weighted by its share, so
    // that the sum over the workers is the whole batch's mean and its gradient.
    torch::Tensor loss = trainingLoss(net_->forward(b.inputs.to(device_)), b.targets.to(device_)) *
                         (double(share.count) / double(o.batch_size));
    loss.backward();
    // Exactly zero in theory, rounding noise in practice (Network::biasesBeforeBatchNorm).
    for (const torch::Tensor& b : net_->biasesBeforeBatchNorm())
      if (b.grad().defined()) b.mutable_grad().zero_();
    std::vector<torch::Tensor> grads;
    for (const auto& p : net_->parameters()) {
      if (!p.grad().defined()) p.mutable_grad() = torch::zeros_like(p);
      grads.push_back(p.grad());
    }
    double l = loss.item<double>();
    if (group->size() > 1) {
      std::vector<torch::Tensor> sums = grads;
      sums.push_back(torch::full({1}, l));
      group->allReduceSum(sums, "gradient of step " + std::to_string(step + 1));
      l = sums.back().item<double>();
    }
    // Stop before a non-finite value reaches the weights: last.pt keeps the last finite step.
    // Checked on the sums, so that every worker sees the same values and stops at the same step.
    learning::requireFiniteLoss(l, "the training loss", step + 1, saved_path, saved_step);
    learning::requireFiniteGradients(grads, step + 1, saved_path, saved_step);
    adam.step();
    ++step;
    running = std::isnan(running) ? l : 0.9 * running + 0.1 * l;
    double val = std::numeric_limits<double>::quiet_NaN();
    if (o.validate_every > 0 && (step % std::size_t(o.validate_every) == 0 || done + 1 == this_run)) {
      val = validate();
      last_message = "validation success " + fmt(100 * val, 3) + "% on " + std::to_string(validation.size()) +
                     " held-out examples at step " + std::to_string(step);
      spdlog::info("grconvnet: {}", last_message);
    }
    curve.add(double(step), {l, val});
    if (writer) progress.update(done + 1, "loss " + fmt(running));
    if (step % std::size_t(o.checkpoint_every) == 0) {
      save(last, true);
      saved_step = step;
      saved_path = last;
    }
  }
  if (writer) progress.finish("loss " + fmt(running));
  if (step > first_step) {
    const double n = double(step - first_step);
    const double per_step = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count() / n;
    spdlog::info("grconvnet: {:.0f} ms a step ({:.3f} steps/s), {} images a step over {} worker(s)", 1000.0 * per_step,
                 1.0 / per_step, o.batch_size, group->size());
    if (group->size() > 1)
      spdlog::info("rank {} of {}: {:.1f} ms a step in collectives (batch statistics, gradient sums, waiting for the "
                   "others; {} backend)",
                   group->rank(), group->size(), 1000.0 * group->communicationSeconds() / n,
                   learning::toString(group->backend()));
  }
  net_->eval();
  save(last, true);
  save(final_file, false);

  TrainingSummary s;
  s.final_checkpoint = final_file;
  s.loss_csv = loss_csv;
  s.loss_png = loss_png;
  s.steps = step;
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  s.message = last_message.empty() ? "trained " + std::to_string(step) + " steps" : last_message;
  return s;
}

}  // namespace fewgrasp::grconvnet
