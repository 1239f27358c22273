#include "fewgrasp/world/labels.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "fewgrasp/core/error.h"

namespace fewgrasp::world {
namespace {

// The highest surface of the object at object-frame point q: its height above the object's
// base (0 if none) and the part it belongs to (nullptr if none).
struct TopSurface {
  double height = 0;
  const Part* part = nullptr;
};
TopSurface topOfObject(const ObjectModel& m, const Eigen::Vector2d& q) {
  TopSurface top;
  for (const auto& p : m.parts)
    if (auto t = p.topAt(q); t && (!top.part || *t >= top.height)) top = {*t, &p};  // ties: the later part
  return top;
}

}  // namespace

std::vector<ImageGrasp> pointGrasps(const Scene& scene, std::size_t index, int point, const CameraModel& camera) {
  if (index >= scene.objects.size())
    throw UsageError("pointGrasps: object index " + std::to_string(index) + " but the scene has " +
                     std::to_string(scene.objects.size()) + " objects");
  const PlacedObject& o = scene.objects[index];
  const ObjectModel& m = *o.model;
  if (point < 0 || point >= int(m.points.size()))
    throw UsageError("pointGrasps: object '" + m.id + "' has " + std::to_string(m.points.size()) +
                     " designated points; asked for " + std::to_string(point));
  const DesignatedPoint& dp = m.points[std::size_t(point)];
  std::vector<ImageGrasp> out;
  for (int turn = 0; turn < dp.symmetry_order; ++turn) {
    // Turn k of a symmetric object: the point, its closing direction and p2 turned by
    // k * 360/n about the object origin. Turn 0 is the point as designated and comes first,
    // because callers take the first grasp as the one a person demonstrates.
    const Eigen::Rotation2Dd R(2 * M_PI * turn / dp.symmetry_order);
    const Eigen::Vector2d position = R * dp.position;
    std::string part_name = dp.part;
    double top = 0;
    if (turn == 0) {
      const Part& part = m.parts[std::size_t(m.partIndex(dp.part))];
      top = part.topAt(dp.position).value_or(part.profile.bottom_m + part.profile.height_m);
    } else {
      // A turned copy lies on whichever part is uppermost there (validate() checks it lies on one).
      const TopSurface surface = topOfObject(m, position);
      top = surface.height;
      if (surface.part) part_name = surface.part->name;
    }
    const Eigen::Vector3d P = o.pose.toRobot(position, top);
    const Eigen::Vector2d px = camera.robotToPixel(P);
    const Eigen::Vector2d dir = o.pose.direction(dp.closing_angle_rad + R.angle());
    const Eigen::Vector2d px2 = camera.robotToPixel(P + 0.01 * Eigen::Vector3d(dir.x(), dir.y(), 0));
    const double objectAngle = wrapGraspAngleDeg(std::atan2(-(px2.y() - px.y()), px2.x() - px.x()) * 180.0 / M_PI);

    ImageGrasp g;
    g.grasp.x = px.x();
    g.grasp.y = px.y();
    g.grasp.width_px = camera.metresToPixels(dp.width_m, camera.depthOf(P));
    g.grasp.score = 1.0;
    g.part = part_name;
    g.point = point;
    g.turn = turn;
    if (dp.second_point) {
      const Eigen::Vector2d q = R * *dp.second_point;
      g.second_point_px = camera.robotToPixel(o.pose.toRobot(q, topOfObject(m, q).height));
    }
    if (!dp.any_angle) {
      g.grasp.angle_deg = objectAngle;
      out.push_back(g);
    } else {
      for (int i = 0; i < 6; ++i) {
        g.grasp.angle_deg = wrapGraspAngleDeg(kAnyAngleDemoDeg + 30.0 * i);
        out.push_back(g);
      }
    }
  }
  return out;
}

std::vector<ImageGrasp> objectGrasps(const Scene& scene, std::size_t index, const CameraModel& camera) {
  std::vector<ImageGrasp> out;
  if (index >= scene.objects.size()) return pointGrasps(scene, index, 0, camera);  // throws
  for (int i = 0; i < int(scene.objects[index].model->points.size()); ++i) {
    auto g = pointGrasps(scene, index, i, camera);
    out.insert(out.end(), g.begin(), g.end());
  }
  return out;
}

}  // namespace fewgrasp::world
