// Data-parallel GR-ConvNet training over several processes (c10d Gloo on localhost), run
// through the `fewgrasp train` program on the tiny dataset: two workers with a batch of 2B
// images (B each, batch norm statistics of the whole batch) train the weights one process
// trains with 2B; a run resumes with another number of workers; a worker that dies makes the
// other stop with a clear error; NCCL where it is not built in is refused in one line.
#include <chrono>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "child_process.h"
#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/learning/checkpoint.h"
#include "fewgrasp/learning/distributed.h"
#include "tiny_dataset.h"
#include "training_workers.h"

namespace fewgrasp::grconvnet {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using test::fileText;
using test::finishWithin;
using test::startFewgrasp;
using test::trainToTheEnd;
using test::weightsOf;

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

/// The largest difference of two checkpoints' weights and batch norm statistics relative to
/// each tensor's own size (a running variance of 40 is compared to float precision at 40).
double maxDifference(const learning::NamedTensors& a, const learning::NamedTensors& b) {
  return test::largestDifference(a, b, test::Difference::RelativeAboveOne);
}

TEST(GrConvNetDistributed, TwoWorkersWithABatchOf2BTrainTheWeightsOfOneProcessWith2B) {
  if (!learning::ProcessGroup::available()) GTEST_SKIP() << "built without c10d Gloo";
  // B = 2 images per worker, 2B = 4 per step, k = 3 steps; validation at the end, shared out.
  const fs::path cfg = config("batch4", 4, 3, 3);
  trainToTheEnd(cfg, root() / "one");
  trainToTheEnd(cfg, root() / "two", {"--nproc", "2"});
  const auto one = weightsOf(root() / "one" / "final.pt"), two = weightsOf(root() / "two" / "final.pt");
  // 1e-4, not IGML's 1e-5: the sums over two workers round differently from one sum, and Adam
  // divides each component by its own size, so a component whose gradient is near zero moves
  // by a different part of the learning rate (measured: 2.5e-5, in residuals.3.conv1.weight).
  EXPECT_LT(maxDifference(one, two), 1e-4);
  // The comparison can fail: half the batch (what each worker alone sees) trains other weights
  // (measured: 0.07 in a running variance).
  trainToTheEnd(config("batch2", 2, 3, 3), root() / "half");
  EXPECT_GT(maxDifference(one, weightsOf(root() / "half" / "final.pt")), 1e-3);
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
  EXPECT_LT(test::differenceOfRunsResumedWithAnotherNumberOfWorkers(config("resume", 2, 4), root(), 2,
                                                                    test::Difference::RelativeAboveOne),
            1e-5);
}

TEST(GrConvNetDistributed, AWorkerThatDiesMakesTheOtherStopWithAClearError) {
  if (!learning::ProcessGroup::available()) GTEST_SKIP() << "built without c10d Gloo";
  // Two workers started by hand, meeting through a file store; one killed while both train.
  const test::SurvivingWorker rank0 = test::killOneOfTwoWorkers(config("long", 2, 100000), root() / "dies", root(), "dies");
  const std::string& log = rank0.log;
  EXPECT_EQ(rank0.exit_code, 1) << log;
  EXPECT_LT(rank0.seconds_to_stop, 90.0) << "rank 0 should stop within its 60 s timeout, not hang";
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
