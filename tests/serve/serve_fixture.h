#pragma once
// A hand-made RGB-D recording (two boxes on a table) and a running server over temporary folders.
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "fewgrasp/plugin/registry.h"
#include "fewgrasp/serve/web_server.h"

namespace fewgrasp::serve_test {

/// A fresh empty temporary folder.
std::filesystem::path freshFolder(const std::string& name);

/// Writes frames s00 and s01 (160 x 120, table at 0.60 m, box A at x 20..60 and box B at
/// x 100..140, rows 30..90, tops at 0.55 m) and camera.yaml into `folder`.
void writeTwoBoxRecording(const std::filesystem::path& folder);

/// The number of entries below `folder`, recursively (0 = nothing written).
std::size_t entriesBelow(const std::filesystem::path& folder);

/// A WebServer on a free loopback port, serving in a thread until destroyed.
class RunningServer {
 public:
  RunningServer(std::vector<std::filesystem::path> data, std::filesystem::path out);
  ~RunningServer();
  int port() const { return server_->port(); }

 private:
  plugin::Registry registry_{std::vector<std::filesystem::path>{}};
  std::unique_ptr<serve::WebServer> server_;
  std::thread thread_;
};

}  // namespace fewgrasp::serve_test
