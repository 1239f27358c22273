#include "serve_fixture.h"

#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

namespace fs = std::filesystem;

namespace fewgrasp::serve_test {

fs::path freshFolder(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("fewgrasp_serve_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void writeTwoBoxRecording(const fs::path& folder) {
  fs::create_directories(folder);
  std::ofstream(folder / "camera.yaml") << "camera:\n  width: 160\n  height: 120\n  fx: 200.0\n  fy: 200.0\n  cx: 80.0\n  cy: 60.0\n"
                                           "  robot_from_camera:\n    - [0, -1, 0, 0.45]\n    - [-1, 0, 0, 0]\n    - [0, 0, -1, 0.6]\n";
  for (const char* stem : {"s00", "s01"}) {
    cv::Mat bgr(120, 160, CV_8UC3, cv::Scalar(90, 110, 120));
    cv::Mat depth(120, 160, CV_16UC1, cv::Scalar(600));
    bgr(cv::Rect(20, 30, 40, 60)).setTo(cv::Scalar(40, 40, 220));
    bgr(cv::Rect(100, 30, 40, 60)).setTo(cv::Scalar(220, 80, 40));
    depth(cv::Rect(20, 30, 40, 60)).setTo(550);
    depth(cv::Rect(100, 30, 40, 60)).setTo(550);
    cv::imwrite((folder / (std::string(stem) + "_rgb.png")).string(), bgr);
    cv::imwrite((folder / (std::string(stem) + "_depth.png")).string(), depth);
  }
}

std::size_t entriesBelow(const fs::path& folder) {
  std::size_t n = 0;
  for (auto it = fs::recursive_directory_iterator(folder); it != fs::recursive_directory_iterator(); ++it) ++n;
  return n;
}

RunningServer::RunningServer(std::vector<fs::path> data, fs::path out) {
  serve::ServeOptions o;
  o.port = 0;
  o.data = std::move(data);
  o.out = std::move(out);
  o.web_root = fs::path(FEWGRASP_SOURCE_DIR) / "web";
  o.max_body_bytes = 1 << 20;
  server_ = std::make_unique<serve::WebServer>(o, registry_);
  thread_ = std::thread([this] { server_->run(); });
  // run() binds nothing new (the constructor bound); wait until it accepts.
  for (int i = 0; i < 200 && !server_->running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

RunningServer::~RunningServer() {
  server_->stop();
  thread_.join();
}

}  // namespace fewgrasp::serve_test
