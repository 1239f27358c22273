#pragma once
/// @file `fewgrasp train --nproc N`: starts N copies of this program on this machine as the
/// workers of one multi-process run, the way torchrun's --nproc-per-node does.
#include <string>
#include <vector>

namespace fewgrasp::cli {

/// This program's command line as the kernel holds it (/proc/self/cmdline), argv[0] first.
std::vector<std::string> ownCommandLine();

/// `args` without the option `name` and its value ("--nproc 2" and "--nproc=2").
std::vector<std::string> withoutOption(const std::vector<std::string>& args, const std::string& name);

/// A TCP port on 127.0.0.1 that was free a moment ago (bound to port 0 and released).
int freeLocalPort();

/// Runs `nproc` copies of this program (/proc/self/exe) with `args` (argv[0] first), each with
/// RANK = LOCAL_RANK = i, WORLD_SIZE = LOCAL_WORLD_SIZE = nproc, MASTER_ADDR = 127.0.0.1 and
/// MASTER_PORT (the environment's, or a free port), and waits for them. When one fails, the
/// others are stopped (SIGTERM, then SIGKILL after 10 s), and it returns 1 after printing which
/// rank failed and how (exit status or signal). Returns 0 when every worker succeeded.
int runLocalWorkers(int nproc, const std::vector<std::string>& args);

}  // namespace fewgrasp::cli
