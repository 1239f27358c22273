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

}  // namespace

TrainingSummary GrConvNetPolicy::train(const TrainingRequest& request) {
  // Each worker would train alone and all would write the same files: refuse rather than do that.
  if (const auto env = learning::DistributedEnvironment::fromEnvironment(); env.distributed())
    throw InputError(request.config_file.string() + ": grconvnet trains in one process only (WORLD_SIZE = " +
                     std::to_string(env.world_size) + "); its batch norm would need statistics synchronised "
                     "across workers (docs/igml.md, \"Several processes\")");
  const TrainOptions o = TrainOptions::from(request.params, request.config_file.string());
  learning::setTorchThreads(request.threads);
  const auto start = std::chrono::steady_clock::now();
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
  Progress progress("grconvnet train", this_run);
  double running = std::numeric_limits<double>::quiet_NaN();
  std::string last_message;
  for (std::size_t done = 0; done < this_run; ++done) {
    const double minutes = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / 60;
    if (o.time_limit_minutes > 0 && minutes >= o.time_limit_minutes) {
      spdlog::info("grconvnet: time limit of {} min reached at step {}", o.time_limit_minutes, step);
      break;
    }
    // The examples of a step depend only on the seed and the step number, so resuming
    // continues the same sequence.
    Rng rng = Rng(request.seed).fork(1000 + step);
    std::vector<dataset::ExampleData> batch;
    for (int i = 0; i < o.batch_size; ++i) {
      dataset::ExampleData e = pool[std::size_t(rng.integer(0, std::int64_t(pool.size()) - 1))]->load(data.camera());
      batch.push_back(o.augment ? augmenter.apply(e, rng) : std::move(e));
    }
    const Batch b = makeBatch(batch, input_size_, targets, with_good);
    net_->train();
    for (auto& group : adam.param_groups())
      static_cast<torch::optim::AdamOptions&>(group.options()).lr(o.learning_rate.at(step));
    adam.zero_grad();
    torch::Tensor loss = trainingLoss(net_->forward(b.inputs.to(device_)), b.targets.to(device_));
    // Stop before a non-finite value reaches the weights: last.pt keeps the last finite step.
    learning::requireFiniteLoss(loss.item<double>(), "the training loss", step + 1, saved_path, saved_step);
    loss.backward();
    std::vector<torch::Tensor> grads;
    for (const auto& p : net_->parameters()) grads.push_back(p.grad());
    learning::requireFiniteGradients(grads, step + 1, saved_path, saved_step);
    adam.step();
    ++step;
    const double l = loss.item<double>();
    running = std::isnan(running) ? l : 0.9 * running + 0.1 * l;
    double val = std::numeric_limits<double>::quiet_NaN();
    if (o.validate_every > 0 && (step % std::size_t(o.validate_every) == 0 || done + 1 == this_run)) {
      val = indiscriminateSuccess(*this, validation, with_good);
      last_message = "validation success " + fmt(100 * val, 3) + "% on " + std::to_string(validation.size()) +
                     " held-out examples at step " + std::to_string(step);
      spdlog::info("grconvnet: {}", last_message);
    }
    curve.add(double(step), {l, val});
    progress.update(done + 1, "loss " + fmt(running));
    if (step % std::size_t(o.checkpoint_every) == 0) {
      save(last, true);
      saved_step = step;
      saved_path = last;
    }
  }
  progress.finish("loss " + fmt(running));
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
