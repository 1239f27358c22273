#pragma once
/// @file Where in a container a held object can be set down: floor that earlier objects do not
/// cover, found in the depth view, so that objects go beside each other instead of onto the
/// first one (which leaves them on the rim, not in the box).
#include <optional>

#include <Eigen/Core>

#include "fewgrasp/core/rgbd_image.h"
#include "fewgrasp/execution/container_locator.h"
#include "fewgrasp/execution/held_footprint.h"

namespace fewgrasp::execution {

/// How the inside is searched.
struct FreeSpotOptions {
  double cell_m = 0.002;            ///< grid on which the inside's floor is read from depth
  /// Kept between the object's rectangle and the inner walls: the footprint cut from depth
  /// misses low rims and ends of an object by a few mm.
  double wall_margin_m = 0.008;
  double object_margin_m = 0.005;   ///< kept between the object's rectangle and covered floor
  double floor_tolerance_m = 0.006; ///< surface this little above the floor counts as bare floor
  double rim_margin_m = 0.005;      ///< a spot on top of earlier objects must leave the object's base this far below the rim
};

/// A spot for an object's centroid inside a container.
struct ContainerSpot {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();  ///< robot frame: where the object's centroid goes
  double rest_height_m = 0;  ///< robot z the object will rest on (the floor, or the top of what lies there)
  bool on_floor = true;      ///< false: the floor is full and the object goes onto earlier ones, below the rim
};

/// Searches `inside` (the container as located, centred between its walls; its `inner_along_m`
/// may be 0 when the end walls were not both in sight, and then only the line across its
/// centre is searched) for a spot for an object whose footprint, about its centroid, is a
/// rectangle of half sides `half_extent_m` along the container's across and along directions.
/// Of the spots whose rectangle (with the margins) covers only bare floor, the one farthest
/// from the point under the camera (the floor fills from the far corner, so that the strip an
/// object hides behind it from the camera lies where the floor is full already). When no floor is left: the spot whose rectangle rests lowest,
/// if the object's base would stay below the rim there. nullopt when neither exists.
std::optional<ContainerSpot> freeSpotInContainer(const RgbdImage& view, const ContainerInterior& inside,
                                                 const Eigen::Vector2d& half_extent_m,
                                                 const FreeSpotOptions& options = {});

/// The same for a footprint that is not centred on its centroid: the rectangle from `lo_m` to
/// `hi_m` (offsets from the centroid along the container's across and along directions; lo <=
/// 0 <= hi).
std::optional<ContainerSpot> freeSpotInContainer(const RgbdImage& view, const ContainerInterior& inside,
                                                 const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m,
                                                 const FreeSpotOptions& options = {});

/// Where and how a held object goes into a container.
struct ContainerPlacement {
  ContainerSpot spot;  ///< where its footprint's centroid goes
  double yaw_rad = 0;  ///< the gripper's yaw there (robot frame)
};

/// Puts a held object (its footprint as cut from depth before the grasp, in the gripper's
/// frame) into `inside`: of the gripper yaws that line the footprint up with the box's walls
/// (along the across direction, its reverse, and the two quarter turns), the ones that take
/// the least of the box's length first (objects side by side like books on a shelf: a bulb
/// across the box, where it fits across), then the one nearer `preferred_yaw_rad`; the first
/// with bare floor for it, else the first with a spot on top of earlier objects. nullopt when
/// no yaw has either.
std::optional<ContainerPlacement> placeInContainer(const RgbdImage& view, const ContainerInterior& inside,
                                                   const HeldFootprint& footprint, double preferred_yaw_rad,
                                                   const FreeSpotOptions& options = {});

}  // namespace fewgrasp::execution
