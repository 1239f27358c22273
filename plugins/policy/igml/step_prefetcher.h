/// @file The images of one IGML meta-step (support and query tensors per task) and the loader
/// that prepares the next step's on a worker thread while the network trains on this one.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <torch/types.h>

namespace fewgrasp::igml {

/// One task's tensors: support images and labels, query images and labels.
struct Batch {
  torch::Tensor sx, sy, qx, qy;
};

/// The images of one meta-step, loaded and augmented, and the time that took.
struct StepBatches {
  std::vector<Batch> tasks;
  double seconds = 0;
};

/// Loads one step's batches ahead on a single worker thread kept for the whole run, or in line
/// when not threaded. One thread throughout: with a new thread per step (std::async) the
/// process grew by about 2 MB a step (23 GB at step 11 700) and the loading thread page-faulted
/// its batches afresh each step (168 947 minor faults in 5 s; none with one thread).
/// One step is in flight at a time: request(s), then take() before the next request.
class StepPrefetcher {
 public:
  using Load = std::function<StepBatches(std::size_t)>;
  StepPrefetcher(Load load, bool threaded);
  StepPrefetcher(const StepPrefetcher&) = delete;
  StepPrefetcher& operator=(const StepPrefetcher&) = delete;
  ~StepPrefetcher();

  /// Starts loading `step` (in line: remembers it for take()).
  void request(std::size_t step);
  /// The batches of the step last requested; rethrows what loading threw.
  StepBatches take();

 private:
  void run();

  Load load_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<std::size_t> pending_;
  std::optional<StepBatches> ready_;
  std::exception_ptr error_;
  bool stop_ = false;
  std::thread worker_;  // last: started once the members it uses exist
};

}  // namespace fewgrasp::igml
