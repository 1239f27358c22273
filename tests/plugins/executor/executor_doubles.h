#pragma once
// Test doubles for executor tests: a policy that predicts nothing, a decoder that returns
// grasps the test placed, planners that fail or succeed, and a hand-built synthetic world.
#include <filesystem>
#include <memory>

#include "fewgrasp/core/camera.h"
#include "fewgrasp/decoder/decoder.h"
#include "fewgrasp/executor/executor.h"
#include "fewgrasp/planning/motion_planner.h"
#include "fewgrasp/policy/policy.h"
#include "fewgrasp/world/renderer.h"
#include "fewgrasp/world/synthetic_environment.h"

namespace fewgrasp::execution::test {

/// A policy without weights: its maps are never read (the decoder double ignores them).
class NullPolicy : public Policy {
 public:
  PolicyInfo info() const override { return {MapEncoding::GraspPrimitives, 2, needs_support}; }
  void adapt(const SupportSet& s) override { ++adapted; shots = int(s.examples.size()); }
  void reset() override { ++resets; }
  GraspMaps predict(const RgbdImage&) override { ++predictions; return {}; }
  bool needs_support = false;
  int adapted = 0, resets = 0, predictions = 0, shots = 0;
};

/// Returns the grasps the test set, whatever the maps.
class PresetDecoder : public Decoder {
 public:
  std::vector<DecodedGrasp> decode(const GraspMaps&, const RgbdImage&) const override { return grasps; }
  std::vector<DecodedGrasp> grasps;
};

/// Always fails with a fixed status and reason; records the requests.
class FailingPlanner : public MotionPlanner {
 public:
  std::string describe() const override { return "failing test planner"; }
  planning::PickPlacePlan planPickPlace(const planning::PickPlaceRequest& r) const override {
    requests.push_back(r);
    planning::PickPlacePlan p;
    p.status = planning::PlanningStatus::NoIk;
    p.failed_leg = "pre-grasp";
    p.reason = "the pre-grasp pose is beyond the arm's reach";
    return p;
  }
  mutable std::vector<planning::PickPlaceRequest> requests;
};

/// Always succeeds (with no trajectory: the executor only needs the verdict).
class AcceptingPlanner : public MotionPlanner {
 public:
  std::string describe() const override { return "accepting test planner"; }
  planning::PickPlacePlan planPickPlace(const planning::PickPlaceRequest& r) const override {
    requests.push_back(r);
    planning::PickPlacePlan p;
    p.status = planning::PlanningStatus::Success;
    return p;
  }
  mutable std::vector<planning::PickPlaceRequest> requests;
};

/// A decoded grasp at robot-frame (x, y) on a surface of height `surface_z`, closing along
/// robot yaw, opening `width`, seen through the default camera.
inline DecodedGrasp decoded(int branch, double x, double y, double surface_z, double yaw, double width, double score) {
  const CameraModel cam = world::defaultCamera();
  DecodedGrasp g;
  g.branch = branch;
  const Eigen::Vector3d p(x, y, surface_z);
  const Eigen::Vector2d px = cam.robotToPixel(p);
  g.pixel.x = px.x();
  g.pixel.y = px.y();
  // The default camera's image +u is robot -y and image -v robot +x: image angle = yaw + 90.
  g.pixel.angle_deg = wrapGraspAngleDeg(yaw * 180.0 / M_PI + 90.0);
  g.pixel.width_px = cam.metresToPixels(width, cam.depthOf(p));
  g.pixel.score = score;
  g.robot.position = p;
  g.robot.yaw_rad = yaw;
  g.robot.width_m = width;
  g.robot.score = score;
  return g;
}

/// An episode over `scene` with the default camera, targets o1 and o2 by id, no support.
inline std::unique_ptr<world::SyntheticEnvironment> episode(world::Scene scene, const std::string& o1,
                                                            const std::string& o2) {
  auto renderer = std::make_shared<const world::Renderer>(world::defaultCamera());
  return std::make_unique<world::SyntheticEnvironment>("test/ep0", renderer, std::vector<world::RenderedExample>{},
                                                       std::move(scene), std::array<std::string, 2>{o1, o2},
                                                       std::array<int, 2>{0, 0}, world::NoiseOptions{}, 1);
}

/// A fresh report folder under the build tree.
inline std::filesystem::path reportDir(const std::string& name) {
  const auto d = std::filesystem::path(FEWGRASP_BINARY_DIR) / "test-out" / "executors" / name;
  std::filesystem::remove_all(d);
  return d;
}

inline double metric(const EpisodeResult& r, const std::string& name) {
  for (const auto& [k, v] : r.metrics)
    if (k == name) return v;
  return -1;
}

}  // namespace fewgrasp::execution::test
