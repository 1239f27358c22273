#pragma once
/// @file Progress reporting with rate and ETA for long jobs (training, generation, benchmarks).
#include <chrono>
#include <cstddef>
#include <string>

namespace fewgrasp {

/// Logs "label 37/100 (37%) 2.1 it/s elapsed 0:17 ETA 0:30 [extra]" at info level, at most
/// once per `interval` and always at the end. Not thread safe; one per job.
class Progress {
 public:
  Progress(std::string label, std::size_t total,
           std::chrono::milliseconds interval = std::chrono::milliseconds(2000));
  /// Marks `done` steps complete; `extra` is appended (e.g. "loss 0.031").
  void update(std::size_t done, const std::string& extra = "");
  void finish(const std::string& extra = "");
  double elapsedSeconds() const;

 private:
  void print(std::size_t done, const std::string& extra);
  std::string label_;
  std::size_t total_;
  std::chrono::milliseconds interval_;
  std::chrono::steady_clock::time_point start_, last_print_;
  bool finished_ = false;
};

/// "1:02:03" or "2:03" for a duration in seconds.
std::string formatDuration(double seconds);

}  // namespace fewgrasp
