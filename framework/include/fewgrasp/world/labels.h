#pragma once
/// @file Designated grasps of placed objects as seen in the image.
#include <optional>
#include <string>
#include <vector>

#include "fewgrasp/core/camera.h"
#include "fewgrasp/core/grasp.h"
#include "fewgrasp/world/scene.h"

namespace fewgrasp::world {

/// A designated grasp in pixels.
struct ImageGrasp {
  PlanarGrasp grasp;           ///< image convention (angle = closing direction in [0, 180))
  std::string part;
  int point = 0;               ///< index into ObjectModel::points
  int turn = 0;                ///< which turn of a symmetric point (0: as designated; see DesignatedPoint::symmetry_order)
  std::optional<Eigen::Vector2d> second_point_px;
};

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
