#include "grconvnet_training.h"

#include "fewgrasp/decoder/decoder.h"
#include "fewgrasp/evaluation/metric.h"
#include "fewgrasp/evaluation/task_evaluation.h"
#include "grconvnet_policy.h"
#include "quality_peaks_decoder.h"

namespace fewgrasp::grconvnet {

plugin::ParamSchema TrainOptions::schema() {
  plugin::ParamSchema s;
  s.path("dataset", std::nullopt, "dataset folder written by `fewgrasp dataset generate`");
  s.text("split", std::string("train"), "split whose tasks' training examples are used (validation: held_out)");
  s.integer("steps", 2000, "optimiser steps (batches) in total").range(1, 10000000);
  s.integer("batch_size", 8, "images per batch (the authors' value: 8)").range(1, 256);
  learning::MultiStepSchedule::declare(s, "learning_rate", 1e-3, 1e-7, "Adam learning rate");
  s.integer("checkpoint_every", 50, "steps between writes of last.pt and the loss curve").range(1, 1000000);
  s.integer("validate_every", 50, "steps between validation passes (0 = never)").range(0, 1000000);
  s.integer("validation_examples", 40, "held-out examples judged at each validation").range(1, 100000);
  s.number("time_limit_minutes", 0.0, "stop and save after this much wall time (0 = no limit)").range(0, 1e6);
  s.flag("augment", true, "random shift, rotation, right-angle turns, flips and colour changes");
  s.number("jaw_fraction", 0.5, "breadth of a drawn grasp rectangle as a fraction of its opening").range(0.05, 2.0);
  s.text("labels", std::string("good"),
         "grasps it learns and is validated on: designated (each object's designated points) or good "
         "(those and every good grasp of the dataset's good_grasps)")
      .oneOf({"designated", "good"});
  return s;
}

TrainOptions TrainOptions::from(const plugin::Params& p, const std::string& config_file) {
  TrainOptions o;
  o.dataset = p.path("dataset");
  o.split = p.get<std::string>("split");
  o.steps = p.get<int>("steps");
  o.batch_size = p.get<int>("batch_size");
  o.learning_rate = learning::MultiStepSchedule::read(p, "learning_rate", config_file);
  o.checkpoint_every = p.get<int>("checkpoint_every");
  o.validate_every = p.get<int>("validate_every");
  o.validation_examples = p.get<int>("validation_examples");
  o.time_limit_minutes = p.get<double>("time_limit_minutes");
  o.augment = p.get<bool>("augment");
  o.jaw_fraction = p.get<double>("jaw_fraction");
  o.labels = p.get<std::string>("labels");
  return o;
}

std::vector<PlanarGrasp> indiscriminateLabels(const dataset::ExampleData& example, bool with_good) {
  std::vector<PlanarGrasp> out;
  for (const dataset::ObjectLabel& o : example.objects) {
    for (const dataset::GraspLabel& g : o.grasps) out.push_back(g.grasp);
    if (with_good)
      for (const dataset::GraspLabel& g : o.good_grasps) out.push_back(g.grasp);
  }
  return out;
}

torch::Tensor trainingLoss(const NetworkOutput& out, const torch::Tensor& y) {
  // torch::smooth_l1_loss(input, target, reduction = mean, beta = 1): the authors' F.smooth_l1_loss.
  const auto l = [](const torch::Tensor& a, const torch::Tensor& b) {
    return torch::smooth_l1_loss(a, b, at::Reduction::Mean, 1.0);
  };
  return l(out.quality, y.narrow(1, 0, 1)) + l(out.cos2, y.narrow(1, 1, 1)) + l(out.sin2, y.narrow(1, 2, 1)) +
         l(out.width, y.narrow(1, 3, 1));
}

Batch makeBatch(const std::vector<dataset::ExampleData>& examples, int input_size, const TargetOptions& t,
                bool with_good) {
  std::vector<torch::Tensor> xs, ys;
  for (const dataset::ExampleData& e : examples) {
    xs.push_back(inputTensor(e.image, input_size));
    ys.push_back(targetTensor(indiscriminateLabels(e, with_good), cv::Size(e.image.width(), e.image.height()), t));
  }
  return {torch::stack(xs), torch::stack(ys)};
}

double indiscriminateSuccess(GrConvNetPolicy& policy, const std::vector<dataset::ExampleData>& examples,
                             bool with_good) {
  if (examples.empty()) return 0.0;
  const quality_peaks::QualityPeaksDecoder decoder{quality_peaks::PeakOptions{}};
  int ok = 0;
  for (const dataset::ExampleData& e : examples) {
    const std::vector<PlanarGrasp> truths = indiscriminateLabels(e, with_good);
    if (truths.empty()) continue;
    const std::vector<DecodedGrasp> grasps = decoder.decode(policy.predict(e.image), e.image);
    std::optional<PlanarGrasp> best;
    if (!grasps.empty()) best = grasps.front().pixel;
    const double cell = double(e.image.width()) / evaluation::kMetricGridCells;
    ok += evaluation::judgeBranch(best, truths, {}, cell).correct() ? 1 : 0;
  }
  return double(ok) / double(examples.size());
}

}  // namespace fewgrasp::grconvnet
