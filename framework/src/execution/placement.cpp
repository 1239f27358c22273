#include "fewgrasp/execution/placement.h"

#include "fewgrasp/core/error.h"
#include "fewgrasp/execution/object_geometry.h"

namespace fewgrasp::execution {

std::string toString(Containment c) {
  switch (c) {
    case Containment::Inside: return "inside";
    case Containment::OnRim: return "on_rim";
    case Containment::Outside: return "outside";
  }
  return "?";
}

PlaceResult dropObject(world::Scene& scene, std::shared_ptr<const world::ObjectModel> model, double x, double y,
                       double yaw_rad) {
  if (!model) throw UsageError("dropObject: null object model");
  world::PlacedObject o{std::move(model), {x, y, yaw_rad, 0.0}};
  PlaceResult r;
  double rest = 0;
  for (const auto& p : footprintSamples(o))
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
      if (auto t = topOf(scene.objects[i], p); t && *t > rest) { rest = *t; r.support = int(i); }
  o.pose.base_z = rest;
  r.pose = o.pose;
  r.index = scene.add(o.model, o.pose);
  return r;
}

Containment containment(const world::Scene& scene, std::size_t container, std::size_t object) {
  const std::size_t n = scene.objects.size();
  if (container >= n || object >= n || container == object)
    throw UsageError("containment: container " + std::to_string(container) + " and object " + std::to_string(object) +
                     " must be different indices below " + std::to_string(n));
  const auto& box = scene.objects[container];
  const auto& obj = scene.objects[object];
  std::size_t inside = 0;
  const auto samples = footprintSamples(obj);
  for (const auto& p : samples) inside += topOf(box, p) ? 1 : 0;
  if (inside == 0) return Containment::Outside;
  if (inside < samples.size()) return Containment::OnRim;
  const double rim = box.pose.base_z + box.model->height();
  return obj.pose.base_z < rim - 1e-6 ? Containment::Inside : Containment::OnRim;
}

}  // namespace fewgrasp::execution
