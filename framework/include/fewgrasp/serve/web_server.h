#pragma once
/// @file `fewgrasp serve`: the local web app for demonstrations and inspection (docs/serve.md).
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "fewgrasp/plugin/registry.h"

namespace fewgrasp::serve {

/// How the server is started.
struct ServeOptions {
  std::string host = "127.0.0.1";            ///< loopback unless asked otherwise
  int port = 8780;                           ///< 0 = any free port (tests)
  std::vector<std::filesystem::path> data;   ///< folders the browser may read
  std::filesystem::path out;                 ///< the only folder the server writes into
  std::filesystem::path web_root;            ///< the static pages (web/)
  /// A compare config (`fewgrasp compare`'s file) whose `policies` the Inspect page offers;
  /// empty = no policies.
  std::filesystem::path policies;
  std::size_t max_body_bytes = 32u << 20;    ///< larger requests are refused (413, with a message)
  /// A planner plugin (kind planner, default parameters) that plans the UR5's approach to the
  /// best decoded grasp, drawn over the query; empty = no approach.
  std::string planner;
};

/// The HTTP server: static pages from web_root, a JSON API under /api (docs/serve.md). Bad
/// requests get status 400 (413 for a body over the limit) and a JSON `{"error": "..."}` naming
/// the problem; a refused request changes nothing on disk. Requests run on httplib's worker
/// threads; policies, which are used from one thread at a time, are behind one lock.
class WebServer {
 public:
  /// Checks the folders (InputError naming a missing one), reads the policies file
  /// (ValidationError), and binds; throws InputError if the host and port cannot be bound.
  WebServer(ServeOptions options, const plugin::Registry& registry);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  /// The port bound (the chosen one when options.port was 0).
  int port() const;
  /// Serves until stop() is called (blocks).
  void run();
  /// True while run() accepts connections.
  bool running() const;
  /// Makes run() return; callable from another thread.
  void stop();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace fewgrasp::serve
