#include "fewgrasp/serve/web_server.h"

#include <spdlog/spdlog.h>

#include "fewgrasp/core/error.h"
#include "server_state.h"

namespace fs = std::filesystem;

namespace fewgrasp::serve {
namespace detail {

ServerState::ServerState(ServeOptions o, const plugin::Registry& r)
    : options(std::move(o)), registry(r), paths(options.data, options.out) {
  if (!options.policies.empty()) policies = evaluation::loadCompareConfig(options.policies, registry).policies;
  if (!options.planner.empty()) {
    const plugin::PluginEntry& e = registry.find(plugin::PluginKind::Planner, options.planner);
    const plugin::Params params = plugin::Params::defaults(e.registration.params);
    planner = registry.create<MotionPlanner>(options.planner, params);
    // The TCP path is drawn with the robot the planner plans for (its `robot` parameter when it has one).
    const auto file = params.has("robot") ? params.path("robot") : robot::RobotConfig::defaultUr5File();
    robot = robot::RobotConfig::load(file).model;
  }
}

void replyJson(httplib::Response& res, const Json& body, int status) {
  res.status = status;
  res.set_content(body.dump(), "application/json");
}

void guarded(httplib::Response& res, const std::function<void()>& handle) {
  try {
    handle();
  } catch (const Exception& e) {  // bad input, misuse, a plugin's refusal: the request's fault
    replyJson(res, {{"error", e.what()}}, 400);
  } catch (const std::exception& e) {
    spdlog::error("serve: {}", e.what());
    replyJson(res, {{"error", std::string("internal error: ") + e.what()}}, 500);
  }
}

std::string param(const httplib::Request& req, const std::string& name) {
  if (!req.has_param(name)) throw InputError("request " + req.path + ": missing query parameter '" + name + "'");
  return req.get_param_value(name);
}

std::size_t indexParam(const httplib::Request& req, const std::string& name) {
  const std::string v = param(req, name);
  if (v.empty() || v.size() > 6 || v.find_first_not_of("0123456789") != std::string::npos)
    throw InputError("request " + req.path + ": parameter " + name + " = '" + v + "'; expected a non-negative integer");
  return std::stoul(v);
}

double numberParam(const httplib::Request& req, const std::string& name) {
  const std::string v = param(req, name);
  try {
    std::size_t used = 0;
    const double d = std::stod(v, &used);
    if (used == v.size() && std::isfinite(d)) return d;
  } catch (const std::exception&) {
  }
  throw InputError("request " + req.path + ": parameter " + name + " = '" + v + "'; expected a number");
}

Json jsonBody(const httplib::Request& req) {
  Json j = Json::parse(req.body, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError("request " + req.path + ": the body is not a JSON object");
  return j;
}

template <typename T> T field(const Json& o, const std::string& key, const std::string& where) {
  const auto it = o.find(key);
  if (it == o.end()) throw InputError(where + ": missing key '" + key + "'");
  try {
    return it->get<T>();
  } catch (const Json::exception&) {
    throw InputError(where + ": key '" + key + "' = " + it->dump() + " has the wrong type");
  }
}
template std::string field<std::string>(const Json&, const std::string&, const std::string&);
template double field<double>(const Json&, const std::string&, const std::string&);
template int field<int>(const Json&, const std::string&, const std::string&);
template std::size_t field<std::size_t>(const Json&, const std::string&, const std::string&);
template Json field<Json>(const Json&, const std::string&, const std::string&);

std::string pngDataUrl(const std::string& png) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out = "data:image/png;base64,";
  out.reserve(out.size() + (png.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < png.size(); i += 3) {
    const unsigned v = (unsigned char)png[i] << 16 | (unsigned char)png[i + 1] << 8 | (unsigned char)png[i + 2];
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], k[v & 63]};
  }
  if (i + 1 == png.size()) {
    const unsigned v = (unsigned char)png[i] << 16;
    out += {k[v >> 18], k[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == png.size()) {
    const unsigned v = (unsigned char)png[i] << 16 | (unsigned char)png[i + 1] << 8;
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], '='};
  }
  return out;
}

}  // namespace detail

struct WebServer::State : detail::ServerState {
  using ServerState::ServerState;
};

WebServer::WebServer(ServeOptions options, const plugin::Registry& registry) {
  std::error_code ec;
  if (!fs::is_regular_file(options.web_root / "index.html", ec))
    throw InputError("web pages not found: " + (options.web_root / "index.html").string() + " is missing");
  state_ = std::make_unique<State>(std::move(options), registry);
  auto& http = state_->http;
  http.set_payload_max_length(state_->options.max_body_bytes);
  const std::size_t limit = state_->options.max_body_bytes;
  http.set_error_handler([limit](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    const std::string msg = res.status == 413 ? "request refused: its body is over the limit of " + std::to_string(limit) + " bytes"
                            : res.status == 404 ? "not found: " + req.path
                                                : "request " + req.path + " failed with status " + std::to_string(res.status);
    res.set_content(detail::Json{{"error", msg}}.dump(), "application/json");
  });
  if (!http.set_mount_point("/", state_->options.web_root.string()))
    throw InputError("web pages folder " + state_->options.web_root.string() + " cannot be served");
  detail::addDemonstrateRoutes(*state_);
  detail::addInspectRoutes(*state_);
  const auto& o = state_->options;
  state_->port = o.port == 0 ? http.bind_to_any_port(o.host) : (http.bind_to_port(o.host, o.port) ? o.port : -1);
  if (state_->port <= 0)
    throw InputError("cannot listen on " + o.host + ":" + std::to_string(o.port) + " (in use, or not an address of this machine)");
}

WebServer::~WebServer() { stop(); }

int WebServer::port() const { return state_->port; }

void WebServer::run() { state_->http.listen_after_bind(); }

bool WebServer::running() const { return state_->http.is_running(); }

void WebServer::stop() {
  if (state_) state_->http.stop();
}

}  // namespace fewgrasp::serve
