// Data-parallel meta-training over several processes (c10d Gloo on localhost), run through the
// `fewgrasp train` program on the tiny dataset: two workers with a meta-batch of 2B tasks train
// the weights one process trains with the same meta-batch; a run resumes with another number of
// workers; a worker that dies, or never comes, makes the others stop with a clear error.
#include <chrono>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "child_process.h"
#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/learning/checkpoint.h"
#include "fewgrasp/learning/distributed.h"
#include "tiny_dataset.h"
#include "training_workers.h"

namespace fewgrasp::igml {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

/// The scratch folder of this test process, the tiny dataset in it.
const fs::path& root() { return test::tinyDatasetFolder(); }

/// A training file for a tiny IGML-P on the tiny dataset (3 meta-training tasks, 1 validation task).
fs::path config(const std::string& name, int tasks_per_step, int steps) {
  const fs::path file = root() / (name + ".yaml");
  writeTextAtomically(file, "seed: 3\n"
                                "policy:\n"
                                "  plugin: igml_p\n"
                                "  params: {compact_channels: [4, 4, 4, 4], head_channels: 4, inner_lr: 30.0,\n"
                                "           test_time_augmentation: none, appearance_gamma: 0}\n"
                                "training:\n"
                                "  dataset: " + test::tinyDataset().string() + "\n"
                                "  steps: " + std::to_string(steps) + "\n"
                                "  tasks_per_step: " + std::to_string(tasks_per_step) + "\n"
                                "  support_shots: 1\n"
                                "  query_per_task: 2\n"
                                "  learn_inner_lr: true\n"
                                "  meta_lr: 0.001\n"
                                "  validation_tasks: 1\n"
                                "  validation_shots: 2\n"
                                "  validate_every: 0\n"
                                "  checkpoint_every: 1\n");
  return file;
}

using test::fileText;
using test::finishWithin;
using test::startFewgrasp;
using test::trainToTheEnd;
using test::weightsOf;

/// The largest difference of two checkpoints' weights and learned rates.
double maxDifference(const learning::NamedTensors& a, const learning::NamedTensors& b) {
  return test::largestDifference(a, b, test::Difference::Absolute);
}

TEST(IgmlDistributed, TwoWorkersWithAMetaBatchOf2BTrainTheWeightsOfOneProcessWith2B) {
  if (!learning::ProcessGroup::available()) GTEST_SKIP() << "built without c10d Gloo";
  // B = 2 tasks per worker, 2B = 4 per meta-step, k = 3 steps.
  const fs::path cfg = config("batch4", 4, 3);
  trainToTheEnd(cfg, root() / "one");
  trainToTheEnd(cfg, root() / "two", {"--nproc", "2"});
  const auto one = weightsOf(root() / "one" / "final.pt"), two = weightsOf(root() / "two" / "final.pt");
  EXPECT_LT(maxDifference(one, two), 1e-5);
  // The comparison can fail: half the meta-batch (what each worker alone sees) trains other weights.
  trainToTheEnd(config("batch2", 2, 3), root() / "half");
  EXPECT_GT(maxDifference(one, weightsOf(root() / "half" / "final.pt")), 1e-4);
  // Only rank 0 reports: the summary is printed once.
  const std::string log = fileText(root() / "two.log");
  EXPECT_EQ(log.find("trained 'igml_p'"), log.rfind("trained 'igml_p'")) << log;
  EXPECT_THAT(log, HasSubstr("in collectives"));
}

TEST(IgmlDistributed, ARunResumesWithAnotherNumberOfWorkers) {
  if (!learning::ProcessGroup::available()) GTEST_SKIP() << "built without c10d Gloo";
  EXPECT_LT(test::differenceOfRunsResumedWithAnotherNumberOfWorkers(config("resume", 2, 4), root(), 2,
                                                                    test::Difference::Absolute),
            1e-5);
}

TEST(IgmlDistributed, AWorkerThatDiesMakesTheOtherStopWithAClearError) {
  if (!learning::ProcessGroup::available()) GTEST_SKIP() << "built without c10d Gloo";
  // Two workers started by hand, meeting through a file store (the other rendezvous); one
  // killed while both train.
  const test::SurvivingWorker rank0 = test::killOneOfTwoWorkers(config("long", 2, 100000), root() / "dies", root(), "dies");
  const std::string& log = rank0.log;
  EXPECT_EQ(rank0.exit_code, 1) << log;
  EXPECT_LT(rank0.seconds_to_stop, 90.0) << "rank 0 should stop within its 60 s timeout, not hang";
  EXPECT_THAT(log, HasSubstr("rank 0 of 2: summing the meta-gradient of step")) << log;
  EXPECT_THAT(log, HasSubstr("another worker died or did not answer within 60 s")) << log;
}

TEST(IgmlDistributed, AWorkerWhosePeerNeverComesGivesUpAfterItsTimeout) {
  if (!learning::ProcessGroup::available()) GTEST_SKIP() << "built without c10d Gloo";
  const fs::path cfg = config("alone", 2, 4), log = root() / "alone.log";
  const std::string store = "FEWGRASP_STORE_FILE=" + (root() / "alone_store").string();
  const pid_t pid = startFewgrasp({"train", cfg.string(), "--output", (root() / "alone").string(), "--dist-timeout", "3"},
                          {"RANK=0", "WORLD_SIZE=2", store}, log);
  EXPECT_EQ(finishWithin(pid, std::chrono::seconds(60)), 1) << fileText(log);
  EXPECT_THAT(fileText(log), HasSubstr("rank 0 of 2: could not join the others through the file store"));
  EXPECT_THAT(fileText(log), HasSubstr("within 3 s"));
}

TEST(IgmlDistributed, NprocInsideALaunchedWorkerIsAnError) {
  // Refused before the file is read, so no dataset is needed.
  const fs::path folder = fs::temp_directory_path() / ("fewgrasp_igml_nested_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  writeTextAtomically(folder / "train.yaml", "seed: 1\n");
  const pid_t pid = startFewgrasp({"train", (folder / "train.yaml").string(), "--output", (folder / "out").string(), "--nproc", "2"},
                          {"WORLD_SIZE=2", "RANK=0"}, folder / "log");
  EXPECT_EQ(finishWithin(pid, std::chrono::seconds(60)), 1);
  EXPECT_THAT(fileText(folder / "log"), HasSubstr("--nproc 2 with WORLD_SIZE = 2 already set"));
  fs::remove_all(folder);
}

}  // namespace
}  // namespace fewgrasp::igml
