#pragma once
/// @file Grasps of placed objects as seen in the image: the designated ones (what a person
/// demonstrates) and any other object-frame grasp (the good-grasp label set).
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "fewgrasp/core/camera.h"
#include "fewgrasp/core/grasp.h"
#include "fewgrasp/world/scene.h"

namespace fewgrasp::world {

/// A designated grasp in pixels.
struct ImageGrasp {
  PlanarGrasp grasp;           ///< image convention (angle = closing direction in [0, 180))
  std::string part;
  int point = 0;               ///< index into ObjectModel::points; -1 for a grasp that is not a designated point
  int turn = 0;                ///< which turn of a symmetric point (0: as designated; see DesignatedPoint::symmetry_order)
  std::optional<Eigen::Vector2d> second_point_px;
};

/// A top-down grasp in an object's own frame, so that it follows the object wherever it lies.
struct ObjectGrasp {
  Eigen::Vector2d position{0, 0};  ///< grasp centre (m, object frame)
  double top_m = 0;                ///< height of the object's top surface there, above its base
  double closing_angle_rad = 0;    ///< direction the fingers close, object frame
  double width_m = 0;              ///< gripper opening
  std::string part;                ///< the part under the grasp centre
};

/// `grasp` on scene object `index` as the camera sees it: centre on the top surface,
/// angle in the image convention, width in pixels at that depth; point = -1.
/// Throws UsageError for a bad index.
ImageGrasp imageGrasp(const Scene& scene, std::size_t index, const ObjectGrasp& grasp, const CameraModel& camera);

/// `grasps` (object frame) of scene object `index` in the image, those only whose centre the
/// picture shows on that object: the 3x3 pixels around it lie inside the image, not under
/// another object (the instance map, `instances`, holds index + 1 there) and, where `depth`
/// (CV_32FC1, metres) is given, within kShownDepthToleranceM of the grasp's surface (not the
/// table beside an edge, not a depth hole). Empty maps skip their check.
std::vector<ImageGrasp> shownGrasps(const Scene& scene, std::size_t index, const std::vector<ObjectGrasp>& grasps,
                                    const CameraModel& camera, const cv::Mat& instances,
                                    const cv::Mat& depth = cv::Mat());
/// How far the depth image may differ from a shown grasp's surface at its centre pixel.
inline constexpr double kShownDepthToleranceM = 0.01;

/// The image angle a person uses to demonstrate a grasp on a round part (any angle works).
inline constexpr double kAnyAngleDemoDeg = 90.0;

/// The grasps of designated point `point` of scene object `index`: one for an oriented
/// point; for an any-angle point six (every 30 degrees), the first at kAnyAngleDemoDeg; and
/// that for each of the point's symmetry_order turns, the designated one (turn 0) first.
/// The grasp centre is the point on the part's top surface; width is the point's opening
/// converted to pixels at that depth. Throws UsageError for bad indices.
std::vector<ImageGrasp> pointGrasps(const Scene& scene, std::size_t index, int point,
                                    const CameraModel& camera);
/// Every designated grasp of every point of scene object `index`.
std::vector<ImageGrasp> objectGrasps(const Scene& scene, std::size_t index, const CameraModel& camera);

}  // namespace fewgrasp::world
