// IGML meta-training end to end on the tiny generated dataset: weight averaging survives an
// interrupted run and final.pt holds the mean of the snapshots; loading the images on a second
// thread trains the same weights as loading them in line.
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/learning/checkpoint.h"
#include "fewgrasp/learning/training_guard.h"
#include "igml_policy.h"
#include "tiny_dataset.h"

namespace fewgrasp::igml {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using test::tinyDataset;
using test::tinyDatasetFolder;

plugin::Params smallPolicy() {
  plugin::Params p = plugin::Params::defaults(IgmlPolicy::schema(Variant::P));
  p.set("compact_channels", std::vector<std::int64_t>{4, 4, 4, 4});
  p.set("head_channels", std::int64_t(4));
  p.set("test_time_augmentation", std::string("none"));
  return p;
}

TrainingRequest request(const IgmlPolicy& policy, const fs::path& out, std::int64_t average_from) {
  plugin::Params t;
  const plugin::ParamSchema schema = policy.trainingSchema();  // kept: specs() refers into it
  for (const auto& spec : schema.specs())
    if (spec.default_value) t.set(spec.name, *spec.default_value);
  t.set("dataset", tinyDataset().string());
  t.set("steps", std::int64_t(4));
  t.set("query_per_task", std::int64_t(2));
  t.set("validation_tasks", std::int64_t(1));
  t.set("validate_every", std::int64_t(0));
  t.set("checkpoint_every", std::int64_t(1));
  t.set("learn_inner_lr", true);
  t.set("average_from", average_from);
  t.set("average_every", std::int64_t(1));
  TrainingRequest r;
  r.params = t;
  r.output_dir = out;
  r.seed = 3;
  r.config_file = out / "train.yaml";
  return r;
}

/// Every weight and learned rate of a checkpoint, in the checkpoint's order, optimiser and
/// running mean left out.
std::vector<torch::Tensor> weightsOf(const fs::path& file) {
  std::vector<torch::Tensor> w;
  for (const auto& [name, t] : learning::loadCheckpoint(file).tensors)
    if (name.rfind("adam.", 0) != 0 && name.rfind("average.", 0) != 0) w.push_back(t);
  return w;
}

TEST(IgmlTraining, FinalCheckpointIsTheMeanOfTheSnapshotsAlsoAcrossAResume) {
  // One run straight through: snapshots after steps 2, 3 and 4 are averaged.
  IgmlPolicy straight(smallPolicy(), Variant::P);
  const TrainingSummary s = straight.train(request(straight, tinyDatasetFolder() / "straight", 2));
  ASSERT_EQ(s.steps, 4u);
  const learning::Checkpoint final_ckpt = learning::loadCheckpoint(s.final_checkpoint);
  EXPECT_EQ(final_ckpt.meta("averaged_snapshots"), "3");
  EXPECT_EQ(final_ckpt.meta("averaged_from_step"), "2");

  // The same run stopped after each step and resumed: the weights after steps 2, 3 and 4.
  std::vector<std::vector<torch::Tensor>> snapshots;
  for (int stop = 1; stop <= 4; ++stop) {
    IgmlPolicy part(smallPolicy(), Variant::P);
    TrainingRequest r = request(part, tinyDatasetFolder() / "stepwise", 2);
    r.resume = stop > 1;
    r.max_steps = 1;
    ASSERT_EQ(part.train(r).steps, std::size_t(stop));
    if (stop >= 2) snapshots.push_back(weightsOf(tinyDatasetFolder() / "stepwise" / "last.pt"));
  }
  const auto straight_mean = weightsOf(s.final_checkpoint);
  const auto resumed_mean = weightsOf(tinyDatasetFolder() / "stepwise" / "final.pt");
  ASSERT_EQ(straight_mean.size(), snapshots[0].size());
  ASSERT_EQ(resumed_mean.size(), snapshots[0].size());
  bool last_differs = false;
  for (std::size_t i = 0; i < straight_mean.size(); ++i) {
    const torch::Tensor mean = (snapshots[0][i] + snapshots[1][i] + snapshots[2][i]) / 3.0;
    EXPECT_TRUE(torch::allclose(straight_mean[i], mean, 1e-5, 1e-6)) << "tensor " << i;
    EXPECT_TRUE(torch::allclose(resumed_mean[i], straight_mean[i], 1e-6, 1e-7)) << "tensor " << i;
    last_differs = last_differs || !torch::allclose(snapshots[2][i], mean, 1e-5, 1e-6);
  }
  EXPECT_TRUE(last_differs) << "the mean should not be the last weights";

  // The averaged final.pt loads as a policy checkpoint.
  plugin::Params q = smallPolicy();
  q.set("checkpoint", s.final_checkpoint.string());
  EXPECT_NO_THROW(IgmlPolicy(q, Variant::P));
}

TEST(IgmlTraining, PrefetchingTheNextStepsImagesTrainsTheSameWeights) {
  std::vector<torch::Tensor> runs[2];
  for (const bool prefetch : {false, true}) {
    IgmlPolicy policy(smallPolicy(), Variant::P);
    TrainingRequest r = request(policy, tinyDatasetFolder() / (prefetch ? "prefetch_on" : "prefetch_off"), -1);
    r.params.set("prefetch", prefetch);
    r.params.set("augment", true);  // every random draw of the batches is made on the loading thread
    ASSERT_EQ(policy.train(r).steps, 4u);
    runs[prefetch] = weightsOf(r.output_dir / "final.pt");
  }
  ASSERT_EQ(runs[0].size(), runs[1].size());
  ASSERT_FALSE(runs[0].empty());
  for (std::size_t i = 0; i < runs[0].size(); ++i) EXPECT_TRUE(torch::equal(runs[0][i], runs[1][i])) << "tensor " << i;
}

TEST(IgmlTraining, AveragingThatWouldTakeNoSnapshotIsAnErrorNamingTheKeys) {
  IgmlPolicy policy(smallPolicy(), Variant::P);
  try {
    policy.train(request(policy, tinyDatasetFolder() / "late", 4));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("training.average_from = 4 must be below training.steps = 4"));
  }
}

// A learning rate this large overflows the weights within a step or two; the run once went on
// with NaN losses to a NaN final.pt and exit 0.
TEST(IgmlTraining, DivergenceStopsNamingTheStepAndKeepsTheLastFiniteCheckpoint) {
  IgmlPolicy policy(smallPolicy(), Variant::P);
  TrainingRequest r = request(policy, tinyDatasetFolder() / "diverge", -1);
  r.params.set("meta_lr", 1e30);
  r.params.set("steps", std::int64_t(6));
  try {
    policy.train(r);
    FAIL() << "expected TrainingDiverged";
  } catch (const learning::TrainingDiverged& e) {
    EXPECT_THAT(e.what(), HasSubstr("training diverged at step "));
    if (fs::exists(r.output_dir / "last.pt")) {
      EXPECT_THAT(e.what(), HasSubstr("Last finite checkpoint: " + (r.output_dir / "last.pt").string()));
      EXPECT_NO_THROW(learning::loadCheckpoint(r.output_dir / "last.pt"));  // finite, or it would not load
    }
  }
  EXPECT_FALSE(fs::exists(r.output_dir / "final.pt"));
}

TEST(IgmlTraining, ResumeWithAChangedLearningRateNeedsAllowChanges) {
  const fs::path out = tinyDatasetFolder() / "changed";
  {
    IgmlPolicy first(smallPolicy(), Variant::P);
    TrainingRequest r = request(first, out, -1);
    r.max_steps = 2;
    ASSERT_EQ(first.train(r).steps, 2u);
  }
  IgmlPolicy again(smallPolicy(), Variant::P);
  TrainingRequest r = request(again, out, -1);
  r.resume = true;
  r.params.set("meta_lr", 0.5);
  try {
    again.train(r);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("setting.meta_lr = 0.5, last.pt has 0.0015"));
    EXPECT_THAT(e.what(), HasSubstr("--allow-changes"));
  }
  r.allow_changes = true;
  r.params.set("meta_lr", 0.001);
  EXPECT_EQ(again.train(r).steps, 4u);
}

TEST(IgmlTraining, ResumingWithNoStepLeftSaysSoInsteadOfNanPercent) {
  const fs::path out = tinyDatasetFolder() / "done";
  IgmlPolicy policy(smallPolicy(), Variant::P);
  ASSERT_EQ(policy.train(request(policy, out, -1)).steps, 4u);
  IgmlPolicy again(smallPolicy(), Variant::P);
  TrainingRequest r = request(again, out, -1);
  r.resume = true;
  const TrainingSummary s = again.train(r);
  EXPECT_EQ(s.steps, 4u);
  EXPECT_THAT(s.message, ::testing::Not(HasSubstr("nan")));
  EXPECT_THAT(s.message, HasSubstr("no validation in this run"));
}

TEST(IgmlTraining, CheckpointOfOneVariantIsRefusedByTheOther) {
  IgmlPolicy policy(smallPolicy(), Variant::P);
  const TrainingSummary s = policy.train(request(policy, tinyDatasetFolder() / "variant", -1));
  const plugin::ParamSchema pn_schema = IgmlPolicy::schema(Variant::PN);
  plugin::Params q = plugin::Params::defaults(pn_schema);
  const plugin::Params small = smallPolicy();
  for (const auto& [name, value] : small.values())
    if (pn_schema.find(name)) q.set(name, value);
  q.set("checkpoint", s.final_checkpoint.string());
  try {
    IgmlPolicy pn(q, Variant::PN);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(s.final_checkpoint.string() + ": checkpoint was meta-trained for igml_p but is loaded by igml_pn"));
  }
}

// Model choice for unseen families rests on a split of its own (val_unseen): every train task is
// trained on, the validation judges that split's tasks, and each validation's weights are kept.
TEST(IgmlTraining, ValidationOnAnotherSplitJudgesItsTasksAndKeepsEachValidatedModel) {
  IgmlPolicy policy(smallPolicy(), Variant::P);
  TrainingRequest r = request(policy, tinyDatasetFolder() / "val_split", -1);
  r.params.set("validation_split", std::string("val_unseen"));
  r.params.set("validation_tasks", std::int64_t(0));  // all of them: tiny has one
  r.params.set("validate_every", std::int64_t(2));
  r.params.set("save_validated", true);
  const TrainingSummary s = policy.train(r);
  EXPECT_EQ(s.steps, 4u);
  EXPECT_THAT(s.message, HasSubstr("on 1 held-out tasks"));
  for (const char* step : {"step_2.pt", "step_4.pt"}) {
    const fs::path f = r.output_dir / "validated" / step;
    ASSERT_TRUE(fs::exists(f)) << f;
    EXPECT_FALSE(learning::loadCheckpoint(f).has("adam.m.0")) << "a validated model holds weights only";
  }
  // The last validated model is what final.pt holds (no averaging in this run).
  const auto last = weightsOf(r.output_dir / "validated" / "step_4.pt"), fin = weightsOf(r.output_dir / "final.pt");
  ASSERT_EQ(last.size(), fin.size());
  for (std::size_t i = 0; i < last.size(); ++i) EXPECT_TRUE(torch::equal(last[i], fin[i])) << i;
}

TEST(IgmlTraining, AValidationSplitTheDatasetLacksOrTheTrainSplitIsRefusedNamingIt) {
  IgmlPolicy policy(smallPolicy(), Variant::P);
  for (const std::string split : {"val_unsen", "train"}) {
    TrainingRequest r = request(policy, tinyDatasetFolder() / ("bad_val_" + split), -1);
    r.params.set("validation_split", split);
    try {
      policy.train(r);
      FAIL() << "expected InputError for " << split;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("training.validation_split = " + split));
    }
  }
}

// Imported single-object data (targets: []) has no demonstration to adapt to; IGML refuses it
// by name instead of training on labels that say "no grasp here" everywhere.
TEST(IgmlTraining, ATrainSplitWithAnIndiscriminateTaskIsRefusedNamingIt) {
  const fs::path copy = tinyDatasetFolder() / "indiscriminate";
  fs::copy(tinyDataset(), copy, fs::copy_options::recursive);
  const fs::path task = copy / "train" / "task_000" / "task.yaml";
  std::ifstream in(task);
  std::string text, line;
  bool in_targets = false;
  while (std::getline(in, line)) {
    if (line.rfind("targets:", 0) == 0) {
      text += "targets: []\n";
      in_targets = true;
      continue;
    }
    if (in_targets && line.rfind("  - ", 0) == 0) continue;
    in_targets = false;
    text += line + "\n";
  }
  in.close();
  std::ofstream(task) << text;
  IgmlPolicy policy(smallPolicy(), Variant::P);
  TrainingRequest r = request(policy, tinyDatasetFolder() / "indiscriminate_out", -1);
  r.params.set("dataset", copy.string());
  try {
    policy.train(r);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("train/task_000 has no targets"));
  }
}

}  // namespace
}  // namespace fewgrasp::igml
