#pragma once
/// @file The parallel gripper as the grasp outcome model sees it (immutable description).
///
/// Top-down grasps only: two fingers hang below a palm and close along the grasp's closing
/// direction; the TCP is the centre between the finger tips. Coordinates: metres, robot frame.
namespace fewgrasp::execution {

/// Geometry and grip of a two-finger parallel gripper (Robotiq 2F-85-like by default).
struct GripperModel {
  double stroke_m = 0.085;          ///< largest opening between the finger pads
  double finger_thickness_m = 0.009;///< finger extent along the closing direction
  double finger_width_m = 0.022;    ///< finger (pad) extent across the closing direction
  double finger_length_m = 0.045;   ///< from the finger tips up to the underside of the palm
  double palm_width_m = 0.05;       ///< palm extent across the closing direction
  double grip_force_n = 60.0;       ///< squeezing force of each pad
  /// Effective radius of the pad contact for torsional friction: a pad holds a torque of
  /// friction * force * this radius about the closing axis (uniform pressure on a disc of
  /// radius R gives 2R/3; 7 mm matches a ~10 mm pad).
  double pad_torsion_radius_m = 0.007;
  /// A surface this much above the finger tips still counts as touching them (sensor-free
  /// slack for the descent; smaller overlaps are treated as grazing).
  double contact_tolerance_m = 0.001;

  /// Throws UsageError naming the field whose value is not positive or is inconsistent.
  void validate() const;
};

}  // namespace fewgrasp::execution
