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

/// Runs `fewgrasp train CONFIG --output OUT ARGS...` to its end; its output on failure.
void train(const fs::path& cfg, const fs::path& out, const std::vector<std::string>& more = {}) {
  std::vector<std::string> args{"train", cfg.string(), "--output", out.string()};
  args.insert(args.end(), more.begin(), more.end());
  const fs::path log = out.string() + ".log";
  const int rc = finishWithin(startFewgrasp(args, {}, log), std::chrono::seconds(300));
  ASSERT_EQ(rc, 0) << fileText(log);
}

/// Every weight and learned rate of a checkpoint (optimiser state left out), in order.
std::vector<torch::Tensor> weightsOf(const fs::path& file) {
  std::vector<torch::Tensor> w;
  for (const auto& [name, t] : learning::loadCheckpoint(file).tensors)
    if (name.rfind("adam.", 0) != 0 && name.rfind("average.", 0) != 0) w.push_back(t);
  return w;
}

double maxDifference(const std::vector<torch::Tensor>& a, const std::vector<torch::Tensor>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    worst = std::max(worst, (a[i] - b[i]).abs().max().item<double>());
  return worst;
}

TEST(IgmlDistributed, TwoWorkersWithAMetaBatchOf2BTrainTheWeightsOfOneProcessWith2B) {
  if (!learning::ProcessGroup::available()) GTEST_SKIP() << "built without c10d Gloo";
  // B = 2 tasks per worker, 2B = 4 per meta-step, k = 3 steps.
  const fs::path cfg = config("batch4", 4, 3);
  train(cfg, root() / "one");
  train(cfg, root() / "two", {"--nproc", "2"});
  const auto one = weightsOf(root() / "one" / "final.pt"), two = weightsOf(root() / "two" / "final.pt");
  EXPECT_LT(maxDifference(one, two), 1e-5);
  // The comparison can fail: half the meta-batch (what each worker alone sees) trains other weights.
  train(config("batch2", 2, 3), root() / "half");
  EXPECT_GT(maxDifference(one, weightsOf(root() / "half" / "final.pt")), 1e-4);
  // Only rank 0 reports: the summary is printed once.
  const std::string log = fileText(root() / "two.log");
  EXPECT_EQ(log.find("trained 'igml_p'"), log.rfind("trained 'igml_p'")) << log;
  EXPECT_THAT(log, HasSubstr("in collectives"));
}

TEST(IgmlDistributed, ARunResumesWithAnotherNumberOfWorkers) {
  if (!learning::ProcessGroup::available()) GTEST_SKIP() << "built without c10d Gloo";
  const fs::path cfg = config("resume", 2, 4);
  train(cfg, root() / "straight");
  train(cfg, root() / "two_then_one", {"--nproc", "2", "--max-steps", "2"});
  train(cfg, root() / "two_then_one", {"--resume"});
  train(cfg, root() / "one_then_two", {"--max-steps", "2"});
  train(cfg, root() / "one_then_two", {"--resume", "--nproc", "2"});
  const auto straight = weightsOf(root() / "straight" / "final.pt");
  EXPECT_LT(maxDifference(straight, weightsOf(root() / "two_then_one" / "final.pt")), 1e-5);
  EXPECT_LT(maxDifference(straight, weightsOf(root() / "one_then_two" / "final.pt")), 1e-5);
}

TEST(IgmlDistributed, AWorkerThatDiesMakesTheOtherStopWithAClearError) {
  if (!learning::ProcessGroup::available()) GTEST_SKIP() << "built without c10d Gloo";
  // Two workers started by hand, meeting through a file store (the other rendezvous).
  const fs::path cfg = config("long", 2, 100000), out = root() / "dies";
  const std::vector<std::string> args{"train", cfg.string(), "--output", out.string(), "--dist-timeout", "60"};
  const std::string store = "FEWGRASP_STORE_FILE=" + (root() / "dies_store").string();
  const pid_t rank0 = startFewgrasp(args, {"RANK=0", "WORLD_SIZE=2", store}, root() / "dies_rank0.log");
  const pid_t rank1 = startFewgrasp(args, {"RANK=1", "WORLD_SIZE=2", store}, root() / "dies_rank1.log");
  // Both are training once rank 0 has written the checkpoint of step 1.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(180);
  while (!fs::exists(out / "last.pt") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(fs::exists(out / "last.pt")) << fileText(root() / "dies_rank0.log");
  ::kill(rank1, SIGKILL);
  finishWithin(rank1, std::chrono::seconds(10));
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = finishWithin(rank0, std::chrono::seconds(120));
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string log = fileText(root() / "dies_rank0.log");
  EXPECT_EQ(rc, 1) << log;
  EXPECT_LT(waited, 90.0) << "rank 0 should stop within its 60 s timeout, not hang";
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
