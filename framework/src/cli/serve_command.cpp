// `fewgrasp serve`: the local web app for demonstrations and inspection (docs/serve.md).
#ifdef FEWGRASP_HAVE_SERVE
#include <chrono>
#include <csignal>
#include <iostream>
#include <thread>

#include <unistd.h>

#include "command.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/serve/web_server.h"

namespace fs = std::filesystem;

namespace fewgrasp::cli {
namespace {

volatile std::sig_atomic_t g_stop_requested = 0;

// Only sets a flag: stopping the server is not safe inside a signal handler.
extern "C" void stopOnSignal(int) { g_stop_requested = 1; }

// The pages: share/fewgrasp/web beside the program's tree (build and install alike), else the
// source tree's web/.
fs::path defaultWebRoot() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside = exe.parent_path().parent_path() / "share" / "fewgrasp" / "web";
    if (fs::exists(beside / "index.html", ec)) return beside;
  }
  return fs::path(FEWGRASP_SOURCE_DIR) / "web";
}

void addServeCommand(CLI::App& app, const GlobalOptions&) {
  auto opts = std::make_shared<serve::ServeOptions>();
  auto* cmd = app.add_subcommand(
      "serve",
      "Local web app: demonstrate grasps on RGB-D frames (click o1 and o2, drag angle and opening, mark p2) and save "
      "them as a support set in the dataset format; adapt a policy on a support set and inspect its maps and grasps "
      "on a query. Reads only the --data folders (and --out), writes only into --out. See docs/serve.md.");
  cmd->add_option("--host", opts->host, "Address to listen on (default: loopback only; 0.0.0.0 exposes it to the network)")
      ->capture_default_str();
  cmd->add_option("--port", opts->port, "Port (0 = any free port, printed at start)")->check(CLI::Range(0, 65535))->capture_default_str();
  cmd->add_option("--data", opts->data, "Folder the browser may open (recordings, datasets); repeat for several")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", opts->out, "The only folder the server writes into (support sets, uploads); created if absent")->required();
  cmd->add_option("--policies", opts->policies,
                  "A compare config (e.g. examples/compare/learned.yaml) whose policies the Inspect page offers")
      ->check(CLI::ExistingFile);
  cmd->add_option("--planner", opts->planner,
                  "A planner plugin (e.g. ompl_ur5, default parameters): the Inspect page draws its planned UR5 approach "
                  "to the best grasp");
  cmd->add_option("--web", opts->web_root, "Folder of the pages (default: share/fewgrasp/web of this program's tree)");
  cmd->add_option("--max-body", opts->max_body_bytes, "Largest request body in bytes (uploads, saves)")
      ->check(CLI::Range(std::size_t(1024), std::size_t(1) << 30))->capture_default_str();
  cmd->callback([opts] {
    if (opts->web_root.empty()) opts->web_root = defaultWebRoot();
    // Loading every plugin (Torch among them) takes seconds; without policies or planner none is needed.
    static const plugin::Registry no_plugins{std::vector<fs::path>{}};
    serve::WebServer server(*opts, opts->policies.empty() && opts->planner.empty() ? no_plugins : registry());
    std::signal(SIGINT, stopOnSignal);
    std::signal(SIGTERM, stopOnSignal);
    std::cout << "fewgrasp serve: http://" << (opts->host == "0.0.0.0" ? "127.0.0.1" : opts->host) << ":" << server.port()
              << "/  (data: " << opts->data.size() << " folder(s), out: " << fs::absolute(opts->out).string() << "; Ctrl-C stops)"
              << std::endl;
    std::thread serving([&server] { server.run(); });
    while (!g_stop_requested) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    server.stop();
    serving.join();
  });
}

}  // namespace

FEWGRASP_COMMAND(95, addServeCommand);

}  // namespace fewgrasp::cli
#endif
