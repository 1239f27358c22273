// Data-parallel GR-ConvNet training over several processes (c10d Gloo on localhost), run
// through the `fewgrasp train` program on the tiny dataset: two workers with a batch of 2B
// images (B each, batch norm statistics of the whole batch) train the weights one process
// trains with 2B; a run resumes with another number of workers; a worker that dies makes the
// other stop with a clear error; NCCL where it is not built in is refused in one line.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "child_process.h"
#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/learning/checkpoint.h"
#include "fewgrasp/learning/distributed.h"
#include "tiny_dataset.h"

namespace fewgrasp::grconvnet {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using test::fileText;
using test::finishWithin;
using test::startFewgrasp;

/// The scratch folder of this test process, the tiny dataset in it.
const fs::path& root() { return test::tinyDatasetFolder(); }

/// A training file for a small GR-ConvNet (4 base channels, 48 x 48 input, dropout on) on the
/// tiny dataset.
fs::path config(const std::string& name, int batch_size, int steps, int validate_every = 0) {
  const fs::path file = root() / (name + ".yaml");
  writeTextAtomically(file, "seed: 3\n"
                                "policy:\n"
                                "  plugin: grconvnet\n"
                                "  params: {channels: 4, input_size: 48, dropout: 0.2}\n"
                                "training:\n"
                                "  dataset: " + test::tinyDataset().string() + "\n"
                                "  steps: " + std::to_string(steps) + "\n"
                                "  batch_size: " + std::to_string(batch_size) + "\n"
                                "  learning_rate: 0.001\n"
                                "  labels: designated\n"
                                "  validation_examples: 3\n"
                                "  validate_every: " + std::to_string(validate_every) + "\n"
                                "  checkpoint_every: 1\n");
  return file;
}

/// Runs `fewgrasp train CONFIG --output OUT ARGS...` to its end; its output on failure.
void train(const fs::path& cfg, const fs::path& out, const std::vector<std::string>& more = {}) {
  std::vector<std::string> args{"train", cfg.string(), "--output", out.string()};
  args.insert(args.end(), more.begin(), more.end());
  const fs::path log = out.string() + ".log";
  const int rc = finishWithin(startFewgrasp(args, {}, log), std::chrono::seconds(300));
  ASSERT_EQ(rc, 0) << fileText(log);
}

/// Every weight and batch norm statistic of a checkpoint (Adam's moments left out), in order.
learning::NamedTensors stateOf(const fs::path& file) {
  learning::NamedTensors w;
  for (const auto& [name, t] : learning::loadCheckpoint(file).tensors)
    if (name.rfind("adam.", 0) != 0) w.emplace_back(name, t.to(torch::kFloat64));
  return w;
}

/// The largest difference of two checkpoints' tensors relative to each tensor's own size
/// (|a - b| / max(1, |a|), so a running variance of 40 is compared to float precision at 40).
double maxDifference(const learning::NamedTensors& a, const learning::NamedTensors& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0;
  std::string where;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    EXPECT_EQ(a[i].first, b[i].first);
    const double d = ((a[i].second - b[i].second).abs() / a[i].second.abs().clamp_min(1.0)).max().item<double>();
    if (d > worst) {
      worst = d;
      where = a[i].first;
    }
  }
  std::cout << "largest difference " << worst << " in " << where << "\n";
  return worst;
}

TEST(GrConvNetDistributed, TwoWorkersWithABatchOf2BTrainTheWeightsOfOneProcessWith2B) {
  if (!learning::ProcessGroup::available()) GTEST_SKIP() << "built without c10d Gloo";
  // B = 2 images per worker, 2B = 4 per step, k = 3 steps; validation at the end, shared out.
  const fs::path cfg = config("batch4", 4, 3, 3);
  train(cfg, root() / "one");
  train(cfg, root() / "two", {"--nproc", "2"});
  const auto one = stateOf(root() / "one" / "final.pt"), two = stateOf(root() / "two" / "final.pt");
  // 1e-4, not IGML's 1e-5: the sums over two workers round differently from one sum, and Adam
  // divides each component by its own size, so a component whose gradient is near zero moves
  // by a different part of the learning rate (measured: 2.5e-5, in residuals.3.conv1.weight).
  EXPECT_LT(maxDifference(one, two), 1e-4);
  // The comparison can fail: half the batch (what each worker alone sees) trains other weights
  // (measured: 0.07 in a running variance).
  train(config("batch2", 2, 3, 3), root() / "half");
  EXPECT_GT(maxDifference(one, stateOf(root() / "half" / "final.pt")), 1e-3);
  // Only rank 0 reports, and both runs judge the same validation examples alike.
  const std::string log = fileText(root() / "two.log");
  EXPECT_EQ(log.find("trained 'grconvnet'"), log.rfind("trained 'grconvnet'")) << log;
  EXPECT_THAT(log, HasSubstr("ms a step in collectives"));
  const auto validation = [](const std::string& text) {
    const auto at = text.find("validation success");
    return at == std::string::npos ? std::string("none") : text.substr(at, text.find('\n', at) - at);
  };
  EXPECT_EQ(validation(fileText(root() / "one.log")), validation(log));
}

TEST(GrConvNetDistributed, ARunResumesWithAnotherNumberOfWorkers) {
  if (!learning::ProcessGroup::available()) GTEST_SKIP() << "built without c10d Gloo";
  const fs::path cfg = config("resume", 2, 4);
  train(cfg, root() / "straight");
  train(cfg, root() / "two_then_one", {"--nproc", "2", "--max-steps", "2"});
  train(cfg, root() / "two_then_one", {"--resume"});
  train(cfg, root() / "one_then_two", {"--max-steps", "2"});
  train(cfg, root() / "one_then_two", {"--resume", "--nproc", "2"});
  const auto straight = stateOf(root() / "straight" / "final.pt");
  EXPECT_LT(maxDifference(straight, stateOf(root() / "two_then_one" / "final.pt")), 1e-5);
  EXPECT_LT(maxDifference(straight, stateOf(root() / "one_then_two" / "final.pt")), 1e-5);
}

TEST(GrConvNetDistributed, AWorkerThatDiesMakesTheOtherStopWithAClearError) {
  if (!learning::ProcessGroup::available()) GTEST_SKIP() << "built without c10d Gloo";
  // Two workers started by hand, meeting through a file store.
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
  // Its last collective is a batch norm's sums in the forward pass or the gradient sum.
  EXPECT_THAT(log, HasSubstr("distributed training, rank 0 of 2: summing the ")) << log;
  EXPECT_THAT(log, HasSubstr("another worker died or did not answer within 60 s")) << log;
}

TEST(GrConvNetDistributed, ABatchSmallerThanTheNumberOfWorkersIsAnError) {
  if (!learning::ProcessGroup::available()) GTEST_SKIP() << "built without c10d Gloo";
  const fs::path cfg = config("tiny_batch", 1, 2), log = root() / "tiny_batch.log";
  const pid_t pid = startFewgrasp({"train", cfg.string(), "--output", (root() / "tiny_batch").string(), "--nproc", "2"},
                                  {}, log);
  EXPECT_EQ(finishWithin(pid, std::chrono::seconds(120)), 1) << fileText(log);
  EXPECT_THAT(fileText(log), HasSubstr("training.batch_size = 1 with 2 workers: expected at least one image per worker"));
}

TEST(GrConvNetDistributed, NcclWhereItIsNotBuiltInIsRefusedInOneLine) {
  if (learning::ProcessGroup::ncclAvailable()) GTEST_SKIP() << "this build has NCCL";
  const fs::path cfg = config("nccl", 2, 1), log = root() / "nccl.log";
  const pid_t pid =
      startFewgrasp({"train", cfg.string(), "--output", (root() / "nccl").string(), "--dist-backend", "nccl"}, {}, log);
  EXPECT_EQ(finishWithin(pid, std::chrono::seconds(120)), 1);
  const std::string text = fileText(log);
  EXPECT_THAT(text, HasSubstr("--dist-backend nccl: this fewgrasp was built against a libtorch without NCCL"));
  EXPECT_FALSE(fs::exists(root() / "nccl" / "last.pt")) << "refused before training";
}

}  // namespace
}  // namespace fewgrasp::grconvnet
