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

ImageGrasp imageGrasp(const Scene& scene, std::size_t index, const ObjectGrasp& grasp, const CameraModel& camera) {
  if (index >= scene.objects.size())
    throw UsageError("imageGrasp: object index " + std::to_string(index) + " but the scene has " +
                     std::to_string(scene.objects.size()) + " objects");
  const PlacedObject& o = scene.objects[index];
  const Eigen::Vector3d P = o.pose.toRobot(grasp.position, grasp.top_m);
  const Eigen::Vector2d px = camera.robotToPixel(P);
  // The image angle of the closing direction: project a 1 cm step along it.
  const Eigen::Vector2d dir = o.pose.direction(grasp.closing_angle_rad);
  const Eigen::Vector2d px2 = camera.robotToPixel(P + 0.01 * Eigen::Vector3d(dir.x(), dir.y(), 0));
  ImageGrasp g;
  g.grasp.x = px.x();
  g.grasp.y = px.y();
  g.grasp.angle_deg = wrapGraspAngleDeg(std::atan2(-(px2.y() - px.y()), px2.x() - px.x()) * 180.0 / M_PI);
  g.grasp.width_px = camera.metresToPixels(grasp.width_m, camera.depthOf(P));
  g.grasp.score = 1.0;
  g.part = grasp.part;
  g.point = -1;
  return g;
}

std::vector<ImageGrasp> shownGrasps(const Scene& scene, std::size_t index, const std::vector<ObjectGrasp>& grasps,
                                    const CameraModel& camera, const cv::Mat& instances, const cv::Mat& depth) {
  const int W = camera.intrinsics().width, H = camera.intrinsics().height;
  const auto checkMap = [&](const cv::Mat& m, int type, const std::string& what, const std::string& type_name) {
    if (!m.empty() && (m.cols != W || m.rows != H || m.type() != type))
      throw UsageError("shownGrasps: the " + what + " is " + std::to_string(m.cols) + "x" + std::to_string(m.rows) +
                       " (type " + std::to_string(m.type()) + "); expected " + std::to_string(W) + "x" +
                       std::to_string(H) + " " + type_name);
  };
  checkMap(instances, CV_8UC1, "instance map", "CV_8UC1");
  checkMap(depth, CV_32FC1, "depth image", "CV_32FC1");
  std::vector<ImageGrasp> out;
  for (const ObjectGrasp& og : grasps) {
    ImageGrasp g = imageGrasp(scene, index, og, camera);
    // The 3x3 pixels around the centre, not just the one it rounds to: a reader of the label
    // (written to 2 decimals) may round it to a neighbour, which must show the object too.
    if (!(g.grasp.x >= 1 && g.grasp.y >= 1 && g.grasp.x <= W - 2 && g.grasp.y <= H - 2)) continue;
    const int u = int(std::lround(g.grasp.x)), v = int(std::lround(g.grasp.y));
    const double surface = camera.depthOf(scene.objects[index].pose.toRobot(og.position, og.top_m));
    bool shown = true;
    for (int dv = -1; dv <= 1 && shown; ++dv)
      for (int du = -1; du <= 1 && shown; ++du) {
        if (!instances.empty() && instances.at<std::uint8_t>(v + dv, u + du) != index + 1) shown = false;
        if (!depth.empty() && !(std::abs(double(depth.at<float>(v + dv, u + du)) - surface) <= kShownDepthToleranceM))
          shown = false;
      }
    if (shown) out.push_back(std::move(g));
  }
  return out;
}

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
    ImageGrasp g = imageGrasp(scene, index, {position, top, dp.closing_angle_rad + R.angle(), dp.width_m, part_name}, camera);
    g.point = point;
    g.turn = turn;
    if (dp.second_point) {
      const Eigen::Vector2d q = R * *dp.second_point;
      g.second_point_px = camera.robotToPixel(o.pose.toRobot(q, topOfObject(m, q).height));
    }
    if (!dp.any_angle) {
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
