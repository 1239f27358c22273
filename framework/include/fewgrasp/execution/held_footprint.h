#pragma once
/// @file Where the object under a grasp lies relative to the gripper, read from the depth image
/// before the grasp: so that a place command can put the object's middle, not the gripper's,
/// where the object should go.
///
/// A light bulb held by its base or a mug by its handle hangs far off the tool centre point; a
/// place point computed for the object (the middle of a box's inside) then puts most of the
/// object over the box's wall.
#include <optional>

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/rgbd_image.h"
#include "fewgrasp/planning/planning_types.h"

namespace fewgrasp::execution {

/// How the object seen under a grasp is cut out of the depth image.
struct FootprintOptions {
  double min_height_m = 0.005;  ///< surface at least this high above the table counts as object
  double max_step_m = 0.008;    ///< neighbouring pixels further apart in height belong to different objects
  double max_radius_m = 0.12;   ///< nothing further than this from the grasp point is searched
  double seed_search_px = 4.0;  ///< grasp pixel on a gap (a mug's handle): start at the nearest raised pixel
};

/// The raised surface connected to a pixel, cut out of a region of the depth image.
struct RaisedSurface {
  cv::Rect roi;                         ///< the image region searched
  cv::Mat mask;                         ///< CV_8UC1 over `roi`: nonzero on the surface
  std::vector<Eigen::Vector3d> points;  ///< robot-frame point of each `roi` pixel (row-major; zero without depth)
};

/// Fills, from `pixel` (or the nearest raised pixel within `options.seed_search_px`), the
/// pixels of `roi` at least `options.min_height_m` above the table whose neighbours differ in
/// height by at most `options.max_step_m`. nullopt when `roi` is empty or no raised pixel is
/// near `pixel`. `options.max_radius_m` is not used here (the caller chooses `roi`).
std::optional<RaisedSurface> raisedSurfaceAt(const RgbdImage& view, const Eigen::Vector2d& pixel, const cv::Rect& roi,
                                             const FootprintOptions& options);

/// The footprint of the object under a grasp, in the gripper's frame at the moment of grasping
/// (x along the grasp's yaw, y to its left; origin at the tool centre point).
struct HeldFootprint {
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();  ///< footprint centroid
  double radius_m = 0;                                 ///< farthest footprint point from the centroid
  /// The footprint's smallest and largest offsets from the centroid along the gripper's x and
  /// y: a mug's handle makes them lopsided, so a rectangle symmetric about the centroid would
  /// be much larger than the mug.
  Eigen::Vector2d extent_lo_m = Eigen::Vector2d::Zero(), extent_hi_m = Eigen::Vector2d::Zero();
  double top_m = 0;                                    ///< highest footprint point above the table
};

/// Cuts the raised surface connected to `pixel` (the grasp in the image) out of `view`'s depth
/// and returns its centroid relative to `command` (the TCP position and yaw the arm will use).
/// nullopt when no raised surface is within `seed_search_px` of the grasp pixel.
std::optional<HeldFootprint> heldFootprint(const RgbdImage& view, const PlanarGrasp& pixel,
                                           const InstanceGrasp& command, const FootprintOptions& options = {});

/// Allowance added to a held object's footprint radius for the planner: a pixel at the table
/// is about 1 mm, and sides the top-down camera cannot see may reach a little further out.
constexpr double kHeldObjectMargin = 0.005;

/// The object under a grasp as the planner carries it (planning::HeldObject): the footprint's
/// circle (plus kHeldObjectMargin) from the table up to the highest point seen, relative to
/// `command`. nullopt when heldFootprint finds no raised surface.
std::optional<planning::HeldObject> heldObject(const RgbdImage& view, const PlanarGrasp& pixel,
                                               const InstanceGrasp& command, const FootprintOptions& options = {});

/// The TCP position that puts a held object's footprint centroid at `object_xy` when the
/// gripper is turned to `place_yaw_rad`.
Eigen::Vector2d tcpForObjectAt(const Eigen::Vector2d& object_xy, double place_yaw_rad, const HeldFootprint& footprint);

}  // namespace fewgrasp::execution
