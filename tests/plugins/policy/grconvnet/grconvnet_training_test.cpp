// GR-ConvNet training pieces: indiscriminate labels, the loss, and that Adam steps fit a batch.
#include <gtest/gtest.h>

#include "grconvnet_policy.h"
#include "grconvnet_training.h"
#include "fewgrasp/learning/loss_curve.h"

namespace fewgrasp::grconvnet {
namespace {

dataset::ExampleData twoObjectScene() {
  PinholeIntrinsics k;
  k.fx = k.fy = 300;
  k.cx = k.cy = 64;
  k.width = k.height = 128;
  dataset::ExampleData e;
  e.id = "test/e0";
  e.image.camera = CameraModel(k, Eigen::Isometry3d::Identity());
  e.image.rgb = cv::Mat(128, 128, CV_8UC3, cv::Scalar(60, 60, 60));
  e.image.depth = cv::Mat(128, 128, CV_32FC1, cv::Scalar(0.6f));
  e.image.rgb(cv::Rect(20, 30, 30, 16)).setTo(cv::Scalar(220, 40, 40));
  e.image.depth(cv::Rect(20, 30, 30, 16)).setTo(0.57f);
  e.image.rgb(cv::Rect(80, 80, 14, 30)).setTo(cv::Scalar(40, 200, 40));
  e.image.depth(cv::Rect(80, 80, 14, 30)).setTo(0.56f);
  dataset::ObjectLabel a, b;
  a.object_id = "box_a";
  a.branch = 0;
  dataset::GraspLabel ga;
  ga.grasp = {35, 38, 90, 24, 1};  // across the short side of the red box
  a.grasps = {ga};
  b.object_id = "box_b";
  b.branch = -1;
  dataset::GraspLabel gb1, gb2;
  gb1.grasp = {87, 90, 0, 20, 1};
  gb2.grasp = {87, 100, 0, 20, 1};
  b.grasps = {gb1, gb2};
  e.objects = {a, b};
  return e;
}

TEST(GrConvNetTraining, LabelsAreEveryGraspOfEveryObject) {
  const auto labels = indiscriminateLabels(twoObjectScene());
  ASSERT_EQ(labels.size(), 3u);
  EXPECT_DOUBLE_EQ(labels[0].x, 35);
  EXPECT_DOUBLE_EQ(labels[2].y, 100);
}

TEST(GrConvNetTraining, GoodGraspsJoinTheLabelsUnlessOnlyDesignatedOnesAreAsked) {
  dataset::ExampleData e = twoObjectScene();
  dataset::GraspLabel good;
  good.grasp = {25, 38, 90, 24, 1};  // further along the red box: holds as well
  good.point = -1;
  e.objects[0].good_grasps = {good};
  const auto with = indiscriminateLabels(e, true), without = indiscriminateLabels(e, false);
  ASSERT_EQ(with.size(), 4u);
  EXPECT_DOUBLE_EQ(with[1].x, 25) << "each object's designated grasps, then its good grasps";
  ASSERT_EQ(without.size(), 3u);
  for (const auto& g : without) EXPECT_NE(g.x, 25);
  // The target map marks the good grasp's cell only when asked to.
  TargetOptions t;
  t.size = 128;
  const Batch a = makeBatch({e}, 128, t, true), b = makeBatch({e}, 128, t, false);
  EXPECT_FLOAT_EQ(a.targets[0][0][38][25].item<float>(), 1.0f);
  EXPECT_FLOAT_EQ(b.targets[0][0][38][25].item<float>(), 0.0f);
}

TEST(GrConvNetTraining, LossIsZeroOnlyAtTheTargets) {
  const torch::Tensor y = torch::rand({2, 4, 16, 16});
  NetworkOutput exact{y.narrow(1, 0, 1), y.narrow(1, 1, 1), y.narrow(1, 2, 1), y.narrow(1, 3, 1)};
  EXPECT_FLOAT_EQ(trainingLoss(exact, y).item<float>(), 0.0f);
  NetworkOutput off{y.narrow(1, 0, 1) + 0.5, y.narrow(1, 1, 1), y.narrow(1, 2, 1), y.narrow(1, 3, 1)};
  // smooth-L1 of a 0.5 error is 0.5 * 0.5^2 = 0.125 on the quality map, 0 on the rest.
  EXPECT_NEAR(trainingLoss(off, y).item<float>(), 0.125f, 1e-6);
}

TEST(GrConvNetTraining, AdamStepsFitOneBatch) {
  plugin::Params p = plugin::Params::defaults(GrConvNetPolicy::schema());
  p.set("channels", std::int64_t(8));
  p.set("input_size", std::int64_t(64));
  p.set("dropout", 0.0);
  GrConvNetPolicy policy(p);
  TargetOptions t;
  t.size = 64;
  const Batch b = makeBatch({twoObjectScene(), twoObjectScene()}, 64, t);
  ASSERT_EQ(b.inputs.sizes(), (std::vector<std::int64_t>{2, 4, 64, 64}));
  ASSERT_EQ(b.targets.sizes(), (std::vector<std::int64_t>{2, 4, 64, 64}));
  EXPECT_GT(b.targets[0][0].sum().item<float>(), 0.0f);
  torch::optim::Adam adam(policy.network()->parameters(), torch::optim::AdamOptions(3e-3));
  policy.network()->train();
  double first = 0, last = 0;
  for (int i = 0; i < 30; ++i) {
    adam.zero_grad();
    torch::Tensor loss = trainingLoss(policy.network()->forward(b.inputs), b.targets);
    loss.backward();
    adam.step();
    (i == 0 ? first : last) = loss.item<double>();
  }
  EXPECT_LT(last, 0.5 * first) << "first " << first << " last " << last;
}

}  // namespace
}  // namespace fewgrasp::grconvnet

// train() end to end on a tiny generated dataset: checkpoints, loss curve, resume.
#include <filesystem>
#include <string>

#include "fewgrasp/core/error.h"
#include "fewgrasp/learning/training_guard.h"
#include "tiny_dataset.h"

namespace fewgrasp::grconvnet {
namespace {

namespace fs = std::filesystem;

TEST(GrConvNetTraining, TrainsWritesCheckpointsAndResumes) {
  const fs::path& root = test::tinyDatasetFolder();
  plugin::Params p = plugin::Params::defaults(GrConvNetPolicy::schema());
  p.set("channels", std::int64_t(8));
  p.set("input_size", std::int64_t(64));
  GrConvNetPolicy policy(p);
  plugin::ParamSchema schema = policy.trainingSchema();
  TrainingRequest req;
  plugin::Params t;
  for (const auto& spec : schema.specs())
    if (spec.default_value) t.set(spec.name, *spec.default_value);
  t.set("dataset", test::tinyDataset().string());
  t.set("steps", std::int64_t(4));
  t.set("batch_size", std::int64_t(2));
  t.set("checkpoint_every", std::int64_t(2));
  t.set("validate_every", std::int64_t(2));
  t.set("validation_examples", std::int64_t(3));
  req.params = t;
  req.output_dir = root / "run";
  req.seed = 5;
  req.max_steps = 2;  // stop half way, as an interrupted run would
  TrainingSummary s = policy.train(req);
  EXPECT_EQ(s.steps, 2u);
  EXPECT_TRUE(fs::exists(root / "run" / "last.pt"));
  EXPECT_TRUE(fs::exists(s.loss_csv));

  GrConvNetPolicy resumed(p);
  req.resume = true;
  req.max_steps = 0;
  s = resumed.train(req);
  EXPECT_EQ(s.steps, 4u);  // continued from step 2 to the configured 4
  EXPECT_TRUE(fs::exists(s.final_checkpoint));
  const auto curve = learning::LossCurve::readCsv(s.loss_csv);
  EXPECT_EQ(curve.size(), 4u);
  EXPECT_DOUBLE_EQ(curve.step(3), 4.0);

  // The final checkpoint loads into a fresh policy and records the dataset seed.
  plugin::Params q = p;
  q.set("checkpoint", s.final_checkpoint.string());
  GrConvNetPolicy loaded(q);
  const learning::Checkpoint c = loaded.loadCheckpoint(s.final_checkpoint);
  EXPECT_EQ(c.meta("dataset_seed"), "7");
  EXPECT_EQ(c.meta("step"), "4");

  // A resume may not silently change a setting that decides the weights.
  req.params.set("batch_size", std::int64_t(3));
  GrConvNetPolicy changed(p);
  try {
    changed.train(req);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("setting.batch_size = 3, last.pt has 2"), std::string::npos) << e.what();
  }

  // A learning rate that overflows the weights stops the run, naming the step; no final.pt.
  req.params.set("batch_size", std::int64_t(2));
  req.params.set("learning_rate", 1e30);
  req.resume = false;
  req.output_dir = root / "diverge";
  GrConvNetPolicy diverging(p);
  try {
    diverging.train(req);
    ADD_FAILURE() << "expected TrainingDiverged";
  } catch (const learning::TrainingDiverged& e) {
    EXPECT_NE(std::string(e.what()).find("training diverged at step "), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(root / "diverge" / "final.pt"));
}

}  // namespace
}  // namespace fewgrasp::grconvnet
