#pragma once
// Runs the built `fewgrasp` program with arguments, capturing its exit code and output.
#include <array>
#include <cstdio>
#include <string>

#include <sys/wait.h>

namespace fewgrasp::test {

/// What one run of the program gave.
struct CliRun {
  int exit_code;
  std::string output;  ///< stdout and stderr together
};

inline CliRun runCli(const std::string& args) {
  const std::string cmd = std::string(FEWGRASP_BINARY_DIR) + "/bin/fewgrasp " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), int(buf.size()), p)) out += buf.data();
  const int status = p ? pclose(p) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace fewgrasp::test
