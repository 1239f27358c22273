#pragma once
/// @file Grasp representations: 4-DoF planar grasps in pixels and robot-frame instance grasps.
#include <Eigen/Core>
#include <optional>

namespace fewgrasp {

/// A 4-DoF top-down grasp in image pixels.
/// angle_deg is the direction in which the fingers close, in [0, 180), counter-clockwise from
/// the image +u axis as a person sees the picture; width_px is the opening between the fingers.
struct PlanarGrasp {
  double x = 0, y = 0;
  double angle_deg = 0;
  double width_px = 0;
  double score = 0;
};

/// The paper's robot-frame instance grasp IG_r = (L_r, R_r, W_r, S), eq. (1).
struct InstanceGrasp {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< L_r: centre of the finger tips (m)
  double yaw_rad = 0;                                  ///< R_r: rotation about base z
  double width_m = 0;                                  ///< W_r: opening width (m)
  double score = 0;                                    ///< S: confidence in [0, 1]
};

/// What a decoder returns for one detected instance.
struct DecodedGrasp {
  int branch = 0;        ///< which object branch (0 = o1, 1 = o2)
  PlanarGrasp pixel;     ///< the grasp in the image
  InstanceGrasp robot;   ///< the same grasp in the robot base frame
  /// Two-point (pose-relevant) decoding: the second point p2 in pixels and the object's
  /// orientation, the angle of p1 -> p2 in [0, 360) degrees, image convention as above.
  std::optional<Eigen::Vector2d> second_point_px;
  std::optional<double> object_angle_deg;
};

/// Smallest difference between two grasp angles, with 180-degree symmetry (result in [0, 90]).
double graspAngleDistanceDeg(double a_deg, double b_deg);
/// Angle wrapped into [0, 180).
double wrapGraspAngleDeg(double a_deg);

}  // namespace fewgrasp
