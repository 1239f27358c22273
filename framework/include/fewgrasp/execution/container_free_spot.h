#pragma once
/// @file Where in a container a held object can be set down: floor that earlier objects do not
/// cover, found in the depth view, so that objects go beside each other instead of onto the
/// first one (which leaves them on the rim, not in the box).
#include <optional>

#include <Eigen/Core>

#include "fewgrasp/core/rgbd_image.h"
#include "fewgrasp/execution/container_locator.h"

namespace fewgrasp::execution {

/// How the inside is searched.
struct FreeSpotOptions {
  double cell_m = 0.004;            ///< grid on which the inside's floor is read from depth
  double wall_margin_m = 0.005;     ///< kept between the object's rectangle and the inner walls
  double object_margin_m = 0.004;   ///< kept between the object's rectangle and covered floor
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
/// Of the spots whose rectangle (with the margins) covers only bare floor, the one nearest an
/// end wall, then nearest the grasped wall's side (so that the floor fills from one end and
/// leaves the most room whole). When no floor is left: the spot whose rectangle rests lowest,
/// if the object's base would stay below the rim there. nullopt when neither exists.
std::optional<ContainerSpot> freeSpotInContainer(const RgbdImage& view, const ContainerInterior& inside,
                                                 const Eigen::Vector2d& half_extent_m,
                                                 const FreeSpotOptions& options = {});

}  // namespace fewgrasp::execution
