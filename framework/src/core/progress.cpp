#include "fewgrasp/core/progress.h"

#include <cmath>
#include <cstdio>

#include <spdlog/spdlog.h>

namespace fewgrasp {

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

Progress::Progress(std::string label, std::size_t total, std::chrono::milliseconds interval)
    : label_(std::move(label)), total_(total), interval_(interval),
      start_(std::chrono::steady_clock::now()), last_print_(start_) {}

double Progress::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(std::size_t done, const std::string& extra) {
  const auto now = std::chrono::steady_clock::now();
  if (done >= total_ || now - last_print_ >= interval_) {
    last_print_ = now;
    print(done, extra);
    if (done >= total_) finished_ = true;
  }
}

void Progress::finish(const std::string& extra) {
  if (!finished_) print(total_, extra);
  finished_ = true;
}

void Progress::print(std::size_t done, const std::string& extra) {
  const double t = elapsedSeconds();
  const double rate = t > 0 ? done / t : 0.0;
  const double eta = rate > 0 ? (double(total_) - double(done)) / rate : NAN;
  const double pct = total_ ? 100.0 * double(done) / double(total_) : 100.0;
  spdlog::info("{} {}/{} ({:.0f}%) {:.2f}/s elapsed {} ETA {}{}{}", label_, done, total_, pct, rate,
               formatDuration(t), done >= total_ ? "0:00" : formatDuration(eta),
               extra.empty() ? "" : "  ", extra);
}

}  // namespace fewgrasp
