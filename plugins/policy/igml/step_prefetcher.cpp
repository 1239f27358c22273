#include "step_prefetcher.h"

#include <utility>

#include <ATen/Parallel.h>

namespace fewgrasp::igml {

StepPrefetcher::StepPrefetcher(Load load, bool threaded) : load_(std::move(load)) {
  if (threaded) worker_ = std::thread([this] { run(); });
}

StepPrefetcher::~StepPrefetcher() {
  if (!worker_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void StepPrefetcher::request(std::size_t step) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = step;
  }
  changed_.notify_all();
}

StepBatches StepPrefetcher::take() {
  if (!worker_.joinable()) {
    const std::size_t step = *pending_;
    pending_.reset();
    return load_(step);
  }
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return ready_.has_value() || error_; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  StepBatches out = std::move(*ready_);
  ready_.reset();
  return out;
}

void StepPrefetcher::run() {
  at::init_num_threads();  // this thread takes the intra-op thread count set by --threads
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [this] { return stop_ || pending_.has_value(); });
    if (stop_) return;
    const std::size_t step = *pending_;
    pending_.reset();
    lock.unlock();
    std::optional<StepBatches> out;
    std::exception_ptr error;
    try {
      out = load_(step);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    ready_ = std::move(out);
    error_ = error;
    changed_.notify_all();
  }
}

}  // namespace fewgrasp::igml
