// The real `fewgrasp` program killed with SIGKILL halfway through writing its output: an earlier
// run's report and figures survive unchanged, no half-written folder passes for a finished one,
// and the same command into the same path works afterwards.
//
// The child is started with fork/exec, its staging folder (`.<name>.partial-<pid>`, see
// core/staged_folder.h) is polled for until it holds output, and then the child is killed. If
// the child finishes before that (a fast machine), the job is made larger and tried again, so
// the test never passes without having killed a run midway.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_runner.h"

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

const fs::path kSource = FEWGRASP_SOURCE_DIR;
const std::string kBinary = std::string(FEWGRASP_BINARY_DIR) + "/bin/fewgrasp";

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

/// Every regular file under `dir` (relative path -> content).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[e.path().lexically_relative(dir).string()] = readFile(e.path());
  return out;
}

/// Entries of `parent` whose names start with `prefix`.
std::vector<fs::path> entriesStartingWith(const fs::path& parent, const std::string& prefix) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent, ec))
    if (e.path().filename().string().rfind(prefix, 0) == 0) out.push_back(e.path());
  return out;
}

std::size_t filesUnder(const fs::path& dir) {
  std::size_t n = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    n += it->is_regular_file(ec) ? 1 : 0;
  return n;
}

/// What happened to one child that was to be killed midway.
struct KillOutcome {
  bool killed_midway = false;  ///< SIGKILL sent while its staging folder held `min_files` files
  int exit_code = -1;          ///< when it finished on its own
  fs::path staging;            ///< the staging folder it left
  std::string log;             ///< its stdout and stderr
};

/// Starts `fewgrasp args...`, waits until `<parent>/.<name>.partial-<pid>` holds at least
/// `min_files` files, then kills it with SIGKILL. Gives up (kills too, reports not midway) after
/// `limit`.
KillOutcome runAndKillMidway(const std::vector<std::string>& args, const fs::path& final_path, std::size_t min_files,
                             std::chrono::seconds limit) {
  const fs::path log = fs::temp_directory_path() / ("fewgrasp_kill_test_" + std::to_string(::getpid()) + ".log");
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    std::vector<char*> argv{const_cast<char*>(kBinary.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(kBinary.c_str(), argv.data());
    ::_exit(127);
  }
  KillOutcome out;
  if (pid < 0) return out;
  out.staging = final_path.parent_path() / ("." + final_path.filename().string() + ".partial-" + std::to_string(pid));
  const auto deadline = std::chrono::steady_clock::now() + limit;
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) {
      out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      break;
    }
    const bool ready = filesUnder(out.staging) >= min_files;
    if (ready || std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      out.killed_midway = ready && WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  out.log = readFile(log);
  fs::remove(log);
  return out;
}

/// A small pick pipeline on the built-in scenes, writing frames (figures) into `output`.
void writePipeline(const fs::path& file, int episodes, const std::string& output) {
  std::ostringstream y;
  y << "name: kill_test\nseed: 3\noutput: " << output << "\nepisodes: " << episodes << "\n"
    << "scene:\n  plugin: experiment_scenes\n  params: {scenario: pick_place, episodes: " << std::max(episodes, 5)
    << ", copies: 2, distractors: 2, support: 2}\n"
    << "policy:\n  plugin: template_match\n"
    << "decoder:\n  plugin: quality_peaks\n"
    << "executor:\n  plugin: pick\n  params: {shots: 2, threshold: 0.0, targets: family, place: bin, max_attempts: 2, "
       "max_failures: 2, frames: 3}\n";
  writeFile(file, y.str());
}

}  // namespace

TEST(KilledRun, KilledRunLeavesTheEarlierReportAndFiguresIntactAndTheRerunWorks) {
  const fs::path root = fs::temp_directory_path() / ("fewgrasp_kill_run_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const fs::path pipeline = root / "pipeline.yaml";
  const fs::path out = root / "out";
  writePipeline(pipeline, 1, "out");
  const fewgrasp::test::CliRun first = fewgrasp::test::runCli("run " + pipeline.string());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::map<std::string, std::string> before = snapshot(out);
  ASSERT_TRUE(before.count("report.md"));
  std::size_t figures = 0;
  for (const auto& [name, text] : before) figures += name.rfind("figures/", 0) == 0 ? 1 : 0;
  ASSERT_GE(figures, 1u) << "the earlier run should have written figures for the test to mean something";

  // Kill a larger run into the same folder once its staging folder holds a figure (the marker
  // is its first file); if it finished first, give it more episodes.
  KillOutcome k;
  for (int episodes = 5; episodes <= 40 && !k.killed_midway; episodes *= 2) {
    writePipeline(pipeline, episodes, "out");
    k = runAndKillMidway({"run", pipeline.string()}, out, 2, std::chrono::seconds(300));
    if (!k.killed_midway) {
      // It finished on its own (a fast machine): it must have succeeded; put the earlier output
      // back (the finished run kept it as out.previous) and try a larger run.
      ASSERT_EQ(k.exit_code, 0) << k.log;
      fs::remove_all(out);
      fs::rename(root / "out.previous", out);
    }
  }
  ASSERT_TRUE(k.killed_midway) << "never caught the run midway\n" << k.log;
  EXPECT_TRUE(fs::exists(k.staging)) << "the killed run's files stay where they were written, named as unfinished";

  // The earlier output is exactly as it was: same files, same bytes (so every figure its report
  // links to is there), nothing of the killed run mixed in.
  const std::map<std::string, std::string> after_kill = snapshot(out);
  EXPECT_EQ(after_kill.size(), before.size());
  for (const auto& [name, text] : before) {
    ASSERT_TRUE(after_kill.count(name)) << name << " was lost";
    EXPECT_EQ(after_kill.at(name), text) << name << " changed";
  }
  EXPECT_FALSE(fs::exists(root / "out.previous")) << "a killed run must not move the earlier output aside";

  // The same command works afterwards: a complete new report, the earlier one kept as .previous,
  // and the killed run's leftover removed (its process is gone).
  writePipeline(pipeline, 1, "out");
  const fewgrasp::test::CliRun rerun = fewgrasp::test::runCli("run " + pipeline.string());
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_TRUE(fs::is_regular_file(out / "report.md"));
  EXPECT_EQ(readFile(root / "out.previous" / "report.md"), before.at("report.md"));
  EXPECT_FALSE(fs::exists(k.staging)) << "the killed run's staging folder is left behind for ever";
  EXPECT_THAT(rerun.output, HasSubstr(k.staging.filename().string()));  // and the removal was said
  EXPECT_TRUE(entriesStartingWith(root, ".out.partial-").empty());
  fs::remove_all(root);
}

TEST(KilledRun, KilledDatasetGenerationLeavesNoFolderThatCheckCallsCleanAndRegenerationWorks) {
  const fs::path root = fs::temp_directory_path() / ("fewgrasp_kill_generate_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path ds = root / "ds";
  const std::string config = (kSource / "examples" / "datasets" / "tiny.yaml").string();

  // Killed once a few examples are written (objects.yaml and generation.yaml come first).
  KillOutcome k;
  for (const std::string& cfg : {config, (kSource / "examples" / "datasets" / "default.yaml").string()}) {
    k = runAndKillMidway({"dataset", "generate", cfg, "--out", ds.string()}, ds, 8, std::chrono::seconds(300));
    if (k.killed_midway) break;
    EXPECT_EQ(k.exit_code, 0) << k.log;
    fs::remove_all(ds);
  }
  ASSERT_TRUE(k.killed_midway) << "never caught the generation midway\n" << k.log;

  // Nothing at the final path, so nothing there can be taken for a finished dataset...
  EXPECT_FALSE(fs::exists(ds));
  const fewgrasp::test::CliRun check_final = fewgrasp::test::runCli("-q dataset check " + ds.string());
  EXPECT_NE(check_final.exit_code, 0) << check_final.output;
  // ...and the half folder itself, if someone points check at it, is refused too.
  ASSERT_TRUE(fs::exists(k.staging));
  const fewgrasp::test::CliRun check_half = fewgrasp::test::runCli("-q dataset check " + k.staging.string());
  EXPECT_NE(check_half.exit_code, 0) << check_half.output;

  // Regenerating into the same path works and gives a dataset that check calls clean.
  const fewgrasp::test::CliRun again = fewgrasp::test::runCli("dataset generate " + config + " --out " + ds.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const fewgrasp::test::CliRun check = fewgrasp::test::runCli("-q dataset check " + ds.string());
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_FALSE(fs::exists(k.staging)) << "the killed generation's staging folder is left behind for ever";
  fs::remove_all(root);
}
