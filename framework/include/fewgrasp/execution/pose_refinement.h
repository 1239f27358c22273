#pragma once
/// @file Sub-cell pose of an elongated object (a bottle, a peg) from the depth image around a
/// decoded two-point grasp.
///
/// The two-point decoder reads p1 and p2 from 28 x 28 maps, 16 pixels a cell: even refined
/// between cells, either point can be half a cell (8 mm) off, and the object's axis, the
/// direction p1 -> p2, a few degrees off. A peg whose axis is 3 degrees off the grasp's
/// normal comes down with its tip 2-3 mm to the side once it is turned tip down. The depth
/// image shows the object's outline to about a millimetre: the raised surface connected to
/// p1 is cut out, its principal axis taken (or, for an outline nearly as wide as long, the
/// direction in which its round surface does not slope), then straightened to the midline of its
/// cross-sections (a mug's handle or a bottle's narrow neck does not pull it aside), and p1
/// and p2 are moved onto that midline. Which end is the head is the decoder's (p2's side)
/// unless the camera's own cue says otherwise (`head_end.h`: the narrower end in depth, a rim
/// band in colour): then the axis is turned round and p2 mirrored to the other end. The depth
/// also says whether the decoded points agree with the axis, so a pose the depth contradicts
/// can be refused before the arm moves.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/rgbd_image.h"
#include "fewgrasp/execution/head_end.h"
#include "fewgrasp/world/scene.h"

namespace fewgrasp::execution {

/// How the object is cut out of the depth image and when the decoded pose is refused.
struct PoseRefinementOptions {
  double min_height_m = 0.008;   ///< surface at least this high above the table is object
  double max_step_m = 0.03;      ///< larger height steps between neighbouring pixels split objects
  double max_radius_m = 0.16;    ///< nothing further than this from p1 is part of the object
  double seed_search_px = 8.0;   ///< p1 may be half a cell off the object: start from the nearest raised pixel
  double bin_m = 0.002;          ///< cross-sections along the axis are this long
  /// Cross-sections wider than this times the median width (a mug's handle) do not define
  /// the midline.
  double wide_section_factor = 1.25;
  /// The outline's principal extents must differ by at least this ratio (long / short), or
  /// the axis is ambiguous (a round or square object, two objects touching crosswise).
  double min_elongation = 1.5;
  /// ... unless its surface slopes clearly one way only (a round body lying on its side, seen
  /// end to end about as long as wide, like a short mug with its handle): the surface
  /// gradients' anisotropy (1 - smallest / largest eigenvalue of their second moment) must be
  /// at least this, and the axis is then the direction without slope.
  double min_slope_anisotropy = 0.8;
  /// The decoded p1 -> p2 direction may differ from the depth's axis by at most this much.
  double max_axis_disagreement_deg = 30.0;
  /// ... or this much where the camera's head-end cue is clear (`head_end`): the decoded
  /// p2's direction then decides nothing, the axis is the depth's and the head the cue's.
  double max_axis_disagreement_with_cue_deg = 60.0;
  /// p2 must lie on the object (within this of its outline) ...
  double max_head_off_object_m = 0.010;
  /// ... and in the outer part of its side: at least this fraction of the half-length from
  /// the outline's middle, else the head is not found (which end is the head is unclear).
  double min_head_fraction = 0.3;
  /// Which end is the head from what the camera sees (off by default: the decoder's end).
  HeadEndOptions head_end;
};

/// Why a decoded pose was refused.
enum class PoseRefusal {
  None,
  NoObject,       ///< no raised surface near p1 in the depth image
  AxisAmbiguous,  ///< the outline has no clear long axis
  AxisDisagrees,  ///< p1 -> p2 is far from the outline's axis
  HeadNotFound,   ///< p2 is off the object or not near one of its ends
};
/// "none", "no_object", "axis_ambiguous", "axis_disagrees", "head_not_found".
std::string toString(PoseRefusal refusal);

/// The object's pose refined from the depth image. Robot-frame points lie on the top surface.
struct RefinedPose {
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();  ///< grasping point, moved onto the midline
  Eigen::Vector3d p2 = Eigen::Vector3d::Zero();  ///< second point (head, tip), on the midline within the outline
  Eigen::Vector2d p1_px = Eigen::Vector2d::Zero(), p2_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();  ///< robot-frame unit direction of the midline, towards p2
  Eigen::Vector2d centre = Eigen::Vector2d::Zero(); ///< middle of the outline's extent, on the midline
  double head_yaw_rad = 0;      ///< atan2 of `axis`
  double object_angle_deg = 0;  ///< image angle of p1 -> p2 in [0, 360), the decoder's convention
  double half_length_m = 0;     ///< half the outline's extent along the axis
  double elongation = 0;        ///< long / short principal extent of the outline
  double slope_anisotropy = 0;  ///< how clearly the surface slopes one way only (0: flat or round)
  bool axis_from_slope = false; ///< the outline was too square: the axis came from the surface's slope
  double axis_change_deg = 0;   ///< angle between the decoded p1 -> p2 and `axis`
  std::size_t pixels = 0;       ///< outline pixels used
  HeadEnd head_end;             ///< what the camera's cues said of the head's end (+1: the decoder's end)
  bool head_turned = false;     ///< the cues put the head at the other end than the decoder's p2
  /// Along-axis positions (m from `centre`, towards p2) and widths of the cross-sections.
  std::vector<double> section_t, section_width;
  /// The outline's width across the axis at along-axis position t (m from `centre`), the
  /// median of the sections within 3 mm; 0 outside the object.
  double widthAt(double t) const;
  /// Along-axis position of p1 (m from `centre`).
  double p1T() const { return (p1.head<2>() - centre).dot(axis); }
};

/// The refinement's answer: the pose, or why the decoded pose was refused (with the pose as
/// far as it was found, for the frames and the errors).
struct PoseRefinement {
  std::optional<RefinedPose> pose;
  PoseRefusal refusal = PoseRefusal::NoObject;
  std::string reason;  ///< one line with the numbers
  bool ok() const { return refusal == PoseRefusal::None; }
};

/// Refines a decoded two-point grasp (it must carry second_point_px) from `view`'s depth.
/// Throws UsageError when the grasp has no second point.
PoseRefinement refinePose(const RgbdImage& view, const DecodedGrasp& decoded, const PoseRefinementOptions& options = {});

/// The decoded grasp moved to the refined pose: at p1 shifted `along_m` along the axis,
/// closing across the axis, opening at least the outline's width there, second point and
/// object angle from the refined p1 -> p2 (the same angle on both points).
DecodedGrasp refinedGrasp(const DecodedGrasp& decoded, const RefinedPose& pose, const RgbdImage& view,
                          double along_m = 0);

/// How far a pose is from the world's truth, in the table plane.
struct PoseError {
  double p1_mm = 0, p2_mm = 0;
  double axis_deg = 0;  ///< between the head directions, in [0, 180]
};
/// Errors of p1, p2 (robot frame) and the head direction `head_yaw_rad` against `truth`'s
/// designated point with a second point (the first such point; throws UsageError if none).
PoseError poseError(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, double head_yaw_rad,
                    const world::PlacedObject& truth);
/// Whether `model` has a designated point with a second point (poseError can judge it).
bool hasSecondPoint(const world::ObjectModel& model);
/// The decoded pose's points in the robot frame (p2 read at its pixel's depth) and head yaw.
struct DecodedPose {
  Eigen::Vector2d p1 = Eigen::Vector2d::Zero(), p2 = Eigen::Vector2d::Zero();
  double head_yaw_rad = 0;
};
DecodedPose decodedPose(const DecodedGrasp& decoded, const RgbdImage& view);

/// The scene object with id `id` whose designated p1 is nearest robot-frame `near`; -1 if none.
int nearestInstance(const world::Scene& scene, const std::string& id, const Eigen::Vector2d& near);

}  // namespace fewgrasp::execution
