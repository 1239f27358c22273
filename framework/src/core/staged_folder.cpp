#include "fewgrasp/core/staged_folder.h"

#include <cerrno>

#include <signal.h>
#include <unistd.h>

#include <spdlog/spdlog.h>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"

namespace fs = std::filesystem;

namespace fewgrasp {
namespace {

bool isEmptyFolder(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec) && fs::is_empty(p, ec);
}

// The marker, or (for outputs written before the marker existed) a run's report.md and
// results.csv side by side.
bool isEarlierRun(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_directory(p, ec)) return false;
  return fs::is_regular_file(p / StagedFolder::kMarker, ec) ||
         (fs::is_regular_file(p / "report.md", ec) && fs::is_regular_file(p / "results.csv", ec));
}

fs::path previousOf(const fs::path& final_path) { return final_path.parent_path() / (final_path.filename().string() + ".previous"); }

// The process id in a staging folder's name ("<prefix><digits>"), or -1.
long stagingPid(const std::string& name, const std::string& prefix) {
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0 || name.size() - prefix.size() > 9)
    return -1;
  long pid = 0;
  for (std::size_t i = prefix.size(); i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9') return -1;
    pid = pid * 10 + (name[i] - '0');
  }
  return pid > 0 ? pid : -1;
}

// Staging folders of `final_path` left by killed writers: the process named in the folder's
// name no longer exists. A folder of a live process (a run writing to the same place right now,
// or a reused id) is left alone; so is anything whose name does not end in a process id.
void removeStagingOfDeadProcesses(const fs::path& final_path) {
  const std::string prefix = "." + final_path.filename().string() + ".partial-";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(final_path.parent_path(), ec)) {
    const long pid = stagingPid(e.path().filename().string(), prefix);
    if (pid < 0 || pid == long(::getpid()) || !e.is_directory(ec)) continue;
    if (::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;
    spdlog::warn("removing {}: the unfinished output of process {}, which was stopped before it finished (killed?)",
                 e.path().string(), pid);
    fs::remove_all(e.path(), ec);
  }
}

}  // namespace

void StagedFolder::requireReplaceable(const fs::path& final_path, Replace replace) {
  if (final_path.empty() || final_path.filename().empty() || final_path.filename() == "." || final_path.filename() == "..")
    throw InputError("output folder '" + final_path.string() + "' names no folder; expected a path such as out/run");
  std::error_code ec;
  if (!fs::exists(final_path, ec) || isEmptyFolder(final_path)) return;
  if (replace == Replace::EarlierRun && isEarlierRun(final_path)) {
    const fs::path prev = previousOf(final_path);
    if (fs::exists(prev, ec) && !isEarlierRun(prev) && !isEmptyFolder(prev))
      throw InputError(prev.string() + ": exists and is not the output of a fewgrasp run; it would be replaced by the "
                       "earlier output of " + final_path.string() + "; move it away");
    return;
  }
  if (replace == Replace::EarlierRun)
    throw InputError(final_path.string() + ": output folder exists and is not the output of a fewgrasp run (no " +
                     kMarker + " in it), so it is not replaced; expected a new or empty folder, or one an earlier run wrote");
  throw InputError(final_path.string() + ": output folder exists and is not empty; expected a new or empty folder");
}

StagedFolder::StagedFolder(fs::path final_path, Replace replace) : final_(std::move(final_path)), replace_(replace) {
  requireReplaceable(final_, replace_);
  final_ = fs::absolute(final_).lexically_normal();
  staging_ = final_.parent_path() / ("." + final_.filename().string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(staging_);  // ours: a leftover of an earlier process with the same id
  removeStagingOfDeadProcesses(final_);
  fs::create_directories(staging_);
  if (replace_ == Replace::EarlierRun)
    writeTextAtomically(staging_ / kMarker,
                        "This folder was written by a fewgrasp run. The next run into it replaces it and keeps it as " +
                            final_.filename().string() + ".previous.\n");
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

fs::path StagedFolder::finalName(const fs::path& file) const { return final_ / file.lexically_relative(staging_); }

void StagedFolder::commit() {
  requireReplaceable(final_, replace_);
  std::error_code ec;
  if (isEmptyFolder(final_)) fs::remove(final_);
  if (fs::exists(final_, ec)) {
    const fs::path prev = previousOf(final_);
    if (fs::exists(prev, ec)) {
      spdlog::info("removing {} (the output before the earlier one)", prev.string());
      fs::remove_all(prev);
    }
    fs::rename(final_, prev);
    spdlog::info("the earlier output of {} is kept in {}", final_.string(), prev.string());
  }
  fs::rename(staging_, final_);
  committed_ = true;
}

}  // namespace fewgrasp
