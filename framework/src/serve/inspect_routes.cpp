// The Inspect page's API: adapt a policy on a support set, predict on a query, show its maps.
#include <chrono>

#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/error.h"
#include "fewgrasp/dataset/dataset.h"
#include "fewgrasp/serve/map_views.h"
#include "fewgrasp/robot/robot_model.h"
#include "fewgrasp/serve/recording.h"
#include "server_state.h"

namespace fs = std::filesystem;

namespace fewgrasp::serve::detail {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// The policy and decoder of a label, created on first use (checkpoints load once).
std::pair<std::shared_ptr<Policy>, std::shared_ptr<Decoder>>& instancesOf(ServerState& s, const std::string& label) {
  if (auto it = s.instances.find(label); it != s.instances.end()) return it->second;
  for (const auto& p : s.policies)
    if (p.label == label)
      return s.instances[label] = {s.registry.create<Policy>(p.policy.plugin, p.policy.params),
                                   s.registry.create<Decoder>(p.decoder.plugin, p.decoder.params)};
  std::string known;
  for (const auto& p : s.policies) known += (known.empty() ? "" : ", ") + p.label;
  throw InputError("inspect: no policy '" + label + "'; expected one of: " + (known.empty() ? "(none: start with --policies FILE)" : known));
}

// The support set of a dataset folder: its first task with support examples, or the one named.
SupportSet supportOf(const fs::path& dir, const Json& request, int shots) {
  const dataset::Dataset d = dataset::Dataset::open(dir);
  const std::string want = request.contains("task") ? field<std::string>(request, "task", "inspect: support") : "";
  for (const auto& split : d.splits())
    for (const auto& t : d.tasks(split))
      if ((want.empty() || want == split + "/" + t.id) && !t.support.empty()) {
        if (shots < 1 || shots > int(t.support.size()))
          throw InputError("inspect: " + std::to_string(shots) + " shots; " + split + "/" + t.id + " has " +
                           std::to_string(t.support.size()) + " support example(s)");
        return t.supportSet(shots, d.camera());
      }
  throw InputError("inspect: " + dir.string() + " has no task with support examples" + (want.empty() ? "" : " named '" + want + "'"));
}

// Plans the UR5's approach (home -> pre-grasp -> descend) to the best decoded grasp and draws
// the TCP path of each leg over `overlay`, projected with the query's camera.
Json approachOf(const ServerState& s, const std::vector<DecodedGrasp>& grasps, const RgbdImage& query, cv::Mat& overlay) {
  const DecodedGrasp* best = nullptr;
  for (const auto& g : grasps)
    if (!best || g.pixel.score > best->pixel.score) best = &g;
  if (!best) return {{"status", "no grasp"}, {"reason", "the decoder found no grasp to approach"}};
  planning::PickPlaceRequest request;
  request.grasp = best->robot;
  request.scene = &query;
  request.approach_only = true;
  const planning::PickPlacePlan plan = s.planner->planPickPlace(request);
  Json legs = Json::array();
  const std::array<cv::Scalar, 3> colours = {cv::Scalar(255, 202, 40), cv::Scalar(0, 230, 118), cv::Scalar(255, 64, 129)};
  for (std::size_t l = 0; l < plan.legs.size(); ++l) {
    std::vector<cv::Point> path;
    for (const auto& p : plan.legs[l].points) {
      const Eigen::Vector3d tcp = robot::tcpPose(*s.robot, p.q).translation();
      if (query.camera.depthOf(tcp) <= 0) continue;  // behind the camera: not in the picture
      const Eigen::Vector2d px = query.camera.robotToPixel(tcp);
      path.emplace_back(int(std::lround(px.x())), int(std::lround(px.y())));
    }
    if (path.size() > 1) cv::polylines(overlay, path, false, colours[l % colours.size()], 2, cv::LINE_AA);
    legs.push_back({{"name", plan.legs[l].name}, {"points", plan.legs[l].points.size()}});
  }
  return {{"status", planning::toString(plan.status)}, {"reason", plan.reason}, {"branch", best->branch},
          {"planning_s", plan.planning_seconds}, {"tcp_path_m", plan.tcp_path_length}, {"legs", legs}};
}

}  // namespace

void addInspectRoutes(ServerState& s) {
  s.http.Post("/api/inspect", [&s](const httplib::Request& req, httplib::Response& res) {
    guarded(res, [&] {
      const Json body = jsonBody(req);
      const std::string label = field<std::string>(body, "policy", "inspect");
      const Json support_ref = field<Json>(body, "support", "inspect");
      const Json query_ref = field<Json>(body, "query", "inspect");
      const int shots = body.contains("shots") ? field<int>(body, "shots", "inspect") : 1;
      const SupportSet support = supportOf(
          s.paths.resolveForReading(field<std::size_t>(support_ref, "root", "inspect: support"), field<std::string>(support_ref, "path", "inspect: support")),
          support_ref, shots);
      const Recording rec = Recording::open(
          s.paths.resolveForReading(field<std::size_t>(query_ref, "root", "inspect: query"), field<std::string>(query_ref, "path", "inspect: query")));
      const RgbdImage query = rec.image(field<std::string>(query_ref, "stem", "inspect: query"));

      const std::lock_guard<std::mutex> lock(s.policy_mutex);
      auto& [policy, decoder] = instancesOf(s, label);
      const auto t0 = std::chrono::steady_clock::now();
      policy->adapt(support);
      const double adapt_s = secondsSince(t0);
      const auto t1 = std::chrono::steady_clock::now();
      const GraspMaps maps = policy->predict(query);
      const double predict_s = secondsSince(t1);
      const std::vector<DecodedGrasp> grasps = decoder->decode(maps, query);

      Json branches = Json::array();
      for (int b = 0; b < int(maps.branches.size()); ++b) {
        const BranchViews v = branchViews(maps, b, query);
        branches.push_back({{"branch", b}, {"heat", pngDataUrl(encodePng(v.heat))},
                            {"orientation", pngDataUrl(encodePng(v.orientation))}, {"width", pngDataUrl(encodePng(v.width))}});
      }
      Json decoded = Json::array();
      for (const auto& g : grasps)
        decoded.push_back({{"branch", g.branch}, {"x", g.pixel.x}, {"y", g.pixel.y}, {"angle", g.pixel.angle_deg},
                           {"width", g.pixel.width_px}, {"score", g.pixel.score},
                           {"robot", {{"x", g.robot.position.x()}, {"y", g.robot.position.y()}, {"z", g.robot.position.z()},
                                      {"yaw_deg", g.robot.yaw_rad * 180.0 / M_PI}, {"width_m", g.robot.width_m}}}});
      cv::Mat overlay = graspsOverlay(query, grasps);
      Json out = {{"policy", label}, {"needs_support", policy->info().needs_support},
                  {"encoding", maps.encoding == MapEncoding::GraspPrimitives ? "grasp primitives" : "quality, angle, width"},
                  {"map_size", {maps.cols(), maps.rows()}}, {"adapt_s", adapt_s}, {"predict_s", predict_s},
                  {"branches", branches}, {"grasps", decoded}, {"overlay", pngDataUrl(encodePng(overlay))}};
      if (s.planner) {
        cv::Mat approach = overlay.clone();
        out["approach"] = approachOf(s, grasps, query, approach);
        out["approach"]["image"] = pngDataUrl(encodePng(approach));
      }
      replyJson(res, out);
    });
  });
}

}  // namespace fewgrasp::serve::detail
