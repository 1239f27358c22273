#include "fewgrasp/execution/episode.h"

#include "fewgrasp/core/error.h"
#include "fewgrasp/execution/held_footprint.h"

namespace fewgrasp::execution {

world::SyntheticEnvironment& syntheticWorld(Environment& environment, const std::string& executor) {
  auto* w = dynamic_cast<world::SyntheticEnvironment*>(&environment);
  if (!w)
    throw UsageError("executor '" + executor + "' acts on a synthetic world, but episode '" + environment.id() +
                     "' comes from a scene without one; use the scene plugin experiment_scenes");
  return *w;
}

Perception perceive(Environment& environment, Policy& policy, const Decoder& decoder) {
  Perception p;
  p.view = environment.observe();
  p.grasps = decoder.decode(policy.predict(p.view), p.view);
  return p;
}

const DecodedGrasp* bestGrasp(const std::vector<DecodedGrasp>& grasps, int branch, double threshold,
                              const std::vector<Eigen::Vector2d>& excluded, double exclusion_px) {
  const DecodedGrasp* best = nullptr;
  for (const auto& g : grasps) {
    if (g.branch != branch || g.pixel.score < threshold) continue;
    bool skip = false;
    for (const auto& e : excluded) skip = skip || (Eigen::Vector2d(g.pixel.x, g.pixel.y) - e).norm() < exclusion_px;
    if (skip) continue;
    if (!best || g.pixel.score > best->pixel.score) best = &g;
  }
  return best;
}

std::optional<planning::PickPlacePlan> planPick(const MotionPlanner* planner, const InstanceGrasp& grasp,
                                                const RgbdImage& view, const std::optional<Eigen::Vector3d>& place,
                                                std::uint64_t seed, bool approach_only) {
  if (!planner) return std::nullopt;
  planning::PickPlaceRequest r;
  r.grasp = grasp;
  r.scene = &view;
  r.place = place;
  r.approach_only = approach_only;
  r.seed = seed;
  // What it will carry, seen where the grasp is: transport and place then check it too.
  const Eigen::Vector2d px = view.camera.robotToPixel(grasp.position);
  PlanarGrasp at;
  at.x = px.x();
  at.y = px.y();
  r.held_object = heldObject(view, at, grasp);
  return planner->planPickPlace(r);
}

}  // namespace fewgrasp::execution
