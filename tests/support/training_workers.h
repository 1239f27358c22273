#pragma once
/// @file `fewgrasp train` as worker processes, for the tests of distributed training: a run to
/// its end, two workers of which one is killed, how far two runs' weights are apart, and runs
/// resumed with another number of workers.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "child_process.h"
#include "fewgrasp/learning/checkpoint.h"
#include "fewgrasp/learning/weight_export.h"

namespace fewgrasp::test {

/// Runs `fewgrasp train CONFIG --output OUT MORE...` to its end (300 s at most), its output in
/// `OUT.log`; a fatal test failure showing that output unless it exits 0.
inline void trainToTheEnd(const std::filesystem::path& config, const std::filesystem::path& out,
                          const std::vector<std::string>& more = {}) {
  std::vector<std::string> args{"train", config.string(), "--output", out.string()};
  args.insert(args.end(), more.begin(), more.end());
  const std::filesystem::path log = out.string() + ".log";
  const int rc = finishWithin(startFewgrasp(args, {}, log), std::chrono::seconds(300));
  ASSERT_EQ(rc, 0) << fileText(log);
}

/// What the worker left alone did once its peer was killed.
struct SurvivingWorker {
  int exit_code = -1;            ///< -1: killed, or still running after 120 s
  double seconds_to_stop = 0;    ///< from its peer's death to its own exit
  std::string log;               ///< its whole output
};

/// Starts ranks 0 and 1 of `fewgrasp train CONFIG --output OUT --dist-timeout 60` by hand
/// (RANK, WORLD_SIZE, meeting through a file store in `folder`, logs there as
/// `NAME_rank0.log`, `NAME_rank1.log`), kills rank 1 with SIGKILL once rank 0 has written the
/// checkpoint of step 1 (both are training then), and waits up to 120 s for rank 0 to stop.
inline SurvivingWorker killOneOfTwoWorkers(const std::filesystem::path& config, const std::filesystem::path& out,
                                           const std::filesystem::path& folder, const std::string& name) {
  namespace fs = std::filesystem;
  const std::vector<std::string> args{"train", config.string(), "--output", out.string(), "--dist-timeout", "60"};
  const std::string store = "FEWGRASP_STORE_FILE=" + (folder / (name + "_store")).string();
  const fs::path log0 = folder / (name + "_rank0.log"), log1 = folder / (name + "_rank1.log");
  const pid_t rank0 = startFewgrasp(args, {"RANK=0", "WORLD_SIZE=2", store}, log0);
  const pid_t rank1 = startFewgrasp(args, {"RANK=1", "WORLD_SIZE=2", store}, log1);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(180);
  while (!fs::exists(out / "last.pt") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  SurvivingWorker survivor;
  if (!fs::exists(out / "last.pt")) {
    ::kill(rank0, SIGKILL);
    ::kill(rank1, SIGKILL);
    finishWithin(rank0, std::chrono::seconds(10));
    finishWithin(rank1, std::chrono::seconds(10));
    survivor.log = fileText(log0);
    ADD_FAILURE() << "rank 0 wrote no checkpoint within 180 s:\n" << survivor.log << "\nrank 1:\n" << fileText(log1);
    return survivor;
  }
  ::kill(rank1, SIGKILL);
  finishWithin(rank1, std::chrono::seconds(10));
  const auto t0 = std::chrono::steady_clock::now();
  survivor.exit_code = finishWithin(rank0, std::chrono::seconds(120));
  survivor.seconds_to_stop = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  survivor.log = fileText(log0);
  return survivor;
}

/// The weights of a checkpoint (optimiser state and the running mean of weight averaging left
/// out, as in an exported file), in its order, in double precision.
inline learning::NamedTensors weightsOf(const std::filesystem::path& checkpoint) {
  learning::NamedTensors w = learning::exportableWeights(learning::loadCheckpoint(checkpoint)).tensors;
  for (auto& [name, t] : w) t = t.to(torch::kFloat64);
  return w;
}

/// How a difference of two tensors is measured.
enum class Difference {
  Absolute,        ///< |a - b|
  RelativeAboveOne ///< |a - b| / max(1, |a|): a running variance of 40 compared to float precision at 40
};

/// The largest difference between the tensors of two checkpoints' weights, tensor by tensor in
/// order (a failure where names or counts differ); prints which tensor holds it.
inline double largestDifference(const learning::NamedTensors& a, const learning::NamedTensors& b,
                                Difference measure) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0;
  std::string where;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    EXPECT_EQ(a[i].first, b[i].first);
    torch::Tensor d = (a[i].second - b[i].second).abs();
    if (measure == Difference::RelativeAboveOne) d = d / a[i].second.abs().clamp_min(1.0);
    const double largest = d.max().item<double>();
    if (largest > worst) {
      worst = largest;
      where = a[i].first;
    }
  }
  std::cout << "largest difference " << worst << " in " << where << "\n";
  return worst;
}

/// Trains `config` straight to its end (FOLDER/straight), and again stopped after `stop_after`
/// steps and resumed: with two workers, then one (FOLDER/two_then_one), and with one, then two
/// (FOLDER/one_then_two). The larger of the two resumed runs' differences to the straight one.
inline double differenceOfRunsResumedWithAnotherNumberOfWorkers(const std::filesystem::path& config,
                                                                 const std::filesystem::path& folder, int stop_after,
                                                                 Difference measure) {
  const std::string stop = std::to_string(stop_after);
  trainToTheEnd(config, folder / "straight");
  trainToTheEnd(config, folder / "two_then_one", {"--nproc", "2", "--max-steps", stop});
  trainToTheEnd(config, folder / "two_then_one", {"--resume"});
  trainToTheEnd(config, folder / "one_then_two", {"--max-steps", stop});
  trainToTheEnd(config, folder / "one_then_two", {"--resume", "--nproc", "2"});
  if (::testing::Test::HasFatalFailure()) return 1e300;
  const auto straight = weightsOf(folder / "straight" / "final.pt");
  return std::max(largestDifference(straight, weightsOf(folder / "two_then_one" / "final.pt"), measure),
                  largestDifference(straight, weightsOf(folder / "one_then_two" / "final.pt"), measure));
}

}  // namespace fewgrasp::test
