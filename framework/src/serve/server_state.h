#pragma once
// Private: what the request handlers of `fewgrasp serve` share, and their JSON helpers.
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "fewgrasp/decoder/decoder.h"
#include "fewgrasp/evaluation/compare_config.h"
#include "fewgrasp/planning/motion_planner.h"
#include "fewgrasp/policy/policy.h"
#include "fewgrasp/robot/robot_config.h"
#include "fewgrasp/serve/confined_paths.h"
#include "fewgrasp/serve/web_server.h"

// After every header that uses Eigen: httplib.h brings in <resolv.h>, whose macro `_res`
// would rewrite a parameter name in Eigen's headers.
#include <httplib.h>
#include <nlohmann/json.hpp>

namespace fewgrasp::serve::detail {

using Json = nlohmann::json;

struct ServerState {
  ServerState(ServeOptions o, const plugin::Registry& r);

  ServeOptions options;
  const plugin::Registry& registry;
  ConfinedPaths paths;
  std::vector<evaluation::ComparedPolicy> policies;
  /// The approach planner and the robot whose TCP path is drawn (both null without --planner).
  std::shared_ptr<MotionPlanner> planner;
  std::shared_ptr<const robot::RobotModel> robot;
  /// Guards the policy instances (one thread at a time, policy/policy.h) and their cache.
  std::mutex policy_mutex;
  std::map<std::string, std::pair<std::shared_ptr<Policy>, std::shared_ptr<Decoder>>> instances;
  /// Serialises saves, so two requests cannot both claim one folder name.
  std::mutex write_mutex;
  httplib::Server http;
  int port = 0;
};

/// Runs `handle`, turning fewgrasp's bad-input errors into 400 and anything else into 500,
/// each with `{"error": message}`.
void guarded(httplib::Response& res, const std::function<void()>& handle);
void replyJson(httplib::Response& res, const Json& body, int status = 200);
/// A required query parameter; InputError naming it if absent.
std::string param(const httplib::Request& req, const std::string& name);
/// A required non-negative integer query parameter.
std::size_t indexParam(const httplib::Request& req, const std::string& name);
/// A number from a query parameter.
double numberParam(const httplib::Request& req, const std::string& name);
/// The request body as a JSON object; InputError naming the parse error otherwise.
Json jsonBody(const httplib::Request& req);
/// A key of a JSON object; InputError naming `where` and the key if absent or of another type.
template <typename T> T field(const Json& object, const std::string& key, const std::string& where);
/// PNG bytes as a data: URL for an <img>.
std::string pngDataUrl(const std::string& png);

void addDemonstrateRoutes(ServerState& s);
void addInspectRoutes(ServerState& s);

}  // namespace fewgrasp::serve::detail
