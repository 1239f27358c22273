#include "local_workers.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <thread>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "fewgrasp/core/error.h"

extern char** environ;

namespace fewgrasp::cli {
namespace {

std::string describe(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status))
    return "was killed by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  return "stopped (status " + std::to_string(status) + ")";
}

}  // namespace

std::vector<std::string> ownCommandLine() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> args;
  std::string current;
  for (char c : all) {
    if (c == '\0') {
      args.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) args.push_back(current);
  if (args.empty()) throw UsageError("cannot read this program's command line from /proc/self/cmdline");
  return args;
}

std::vector<std::string> withoutOption(const std::vector<std::string>& args, const std::string& name) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == name) {
      ++i;  // and its value
      continue;
    }
    if (args[i].rfind(name + "=", 0) == 0) continue;
    out.push_back(args[i]);
  }
  return out;
}

int freeLocalPort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw UsageError(std::string("cannot open a socket to find a free port: ") + std::strerror(errno));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof addr;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    throw UsageError("cannot find a free port on 127.0.0.1: " + why);
  }
  ::close(fd);
  return ntohs(addr.sin_port);
}

int runLocalWorkers(int nproc, const std::vector<std::string>& args) {
  const char* port_env = std::getenv("MASTER_PORT");
  const std::string port = port_env && *port_env ? std::string(port_env) : std::to_string(freeLocalPort());
  // The environment of every worker: this one's, with the rendezvous variables replaced.
  std::vector<std::string> base;
  const std::map<std::string, bool> replaced = {{"RANK", true},        {"LOCAL_RANK", true},  {"WORLD_SIZE", true},
                                                {"LOCAL_WORLD_SIZE", true}, {"MASTER_ADDR", true}, {"MASTER_PORT", true}};
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    if (!replaced.count(entry.substr(0, entry.find('=')))) base.push_back(entry);
  }
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::map<pid_t, int> rank_of;
  for (int rank = 0; rank < nproc; ++rank) {
    std::vector<std::string> env = base;
    env.push_back("RANK=" + std::to_string(rank));
    env.push_back("LOCAL_RANK=" + std::to_string(rank));
    env.push_back("WORLD_SIZE=" + std::to_string(nproc));
    env.push_back("LOCAL_WORLD_SIZE=" + std::to_string(nproc));
    env.push_back("MASTER_ADDR=127.0.0.1");
    env.push_back("MASTER_PORT=" + port);
    std::vector<char*> envp;
    for (auto& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    pid_t pid = 0;
    const int rc = ::posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, argv.data(), envp.data());
    if (rc != 0) {
      for (const auto& [p, r] : rank_of) ::kill(p, SIGTERM);
      for (const auto& [p, r] : rank_of) ::waitpid(p, nullptr, 0);
      throw UsageError("cannot start worker " + std::to_string(rank) + ": " + std::strerror(rc));
    }
    rank_of[pid] = rank;
  }
  std::cerr << "fewgrasp: started " << nproc << " workers (ranks 0.." << nproc - 1 << ", rendezvous at 127.0.0.1:" << port
            << "); rank 0 reports\n";
  int result = 0;
  bool kill_pending = false;  // SIGKILL at kill_at for workers that ignore SIGTERM
  std::chrono::steady_clock::time_point kill_at{};
  while (!rank_of.empty()) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid < 0 && errno != EINTR) break;
    if (pid <= 0) {
      // Only workers not yet reaped are signalled: their pids are still theirs.
      if (kill_pending && std::chrono::steady_clock::now() >= kill_at) {
        for (const auto& [p, r] : rank_of) ::kill(p, SIGKILL);
        kill_pending = false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    const auto it = rank_of.find(pid);
    if (it == rank_of.end()) continue;
    const int rank = it->second;
    rank_of.erase(it);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) continue;
    if (result == 0) {
      // The first failure: the others could only wait for it until their timeout, so stop them.
      std::cerr << "fewgrasp: error: worker rank " << rank << " (pid " << pid << ") " << describe(status)
                << "; stopping the other " << rank_of.size() << " worker(s)\n";
      for (const auto& [p, r] : rank_of) ::kill(p, SIGTERM);
      kill_at = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      kill_pending = true;
      result = 1;
    }
  }
  return result;
}

}  // namespace fewgrasp::cli
