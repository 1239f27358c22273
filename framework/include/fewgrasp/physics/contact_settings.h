#pragma once
/// @file The MuJoCo contact and solver settings of the physics backend, chosen once for every
/// grasp (docs/physics.md says why each value).
namespace fewgrasp::physics {

/// Contact model and solver of the MuJoCo world. The defaults are the settings the agreement
/// study was run with; tests and the study change them only to show their effect.
struct ContactSettings {
  /// Contact dimensionality of boxes, the table and the hand: 3 = sliding friction only. A pad
  /// on a box face touches it at up to 8 points spread over the overlap, and those points
  /// resist twisting as a real contact patch does.
  int condim = 3;
  /// Contact dimensionality of convex-mesh parts (MuJoCo uses the larger of two geoms' values):
  /// 4 = sliding plus torsional friction. A mesh touches a pad at a single point, which alone
  /// would let the part spin freely about it; torsional friction stands in for the patch.
  int mesh_condim = 4;
  /// Torsional friction coefficient (m) per unit sliding friction of the part: a contact of
  /// dimension 4 holds friction * this * normal force about its normal (the outcome model's
  /// pad_torsion_radius_m, 7 mm).
  double torsional_per_friction_m = 0.007;
  double solref_timeconst_s = 0.01;  ///< contact stiffness: time constant of the soft constraint
  double solref_damping_ratio = 1.0; ///< 1 = critically damped
  /// Impedance: how much of the contact force is "hard". With 0.95 / 0.99 two 60 N pads squeezed
  /// a part of a few grams through a pad; 0.99 / 0.999 stop it within a millimetre.
  double solimp_d0 = 0.99, solimp_dwidth = 0.999, solimp_width_m = 0.001;
  /// Frictional over normal impedance (with the elliptic cone): at 10 a light part squeezed on a
  /// sloping flank crept 20-30 mm down the pads during the lift; at 100 it holds where rigid
  /// Coulomb friction holds.
  double impratio = 100.0;
  /// Every object moves under the pads as if it weighed at least this (armature on its free
  /// joint: inertia without weight; rotational armature the same mass at the object's extent
  /// radius). A soft contact's give grows with the force over the mass it pushes, so 60 N on a
  /// few grams let the pads pass through or the part creep; its weight is unchanged.
  double min_contact_mass_kg = 0.1;
  double timestep_s = 0.002;
  /// MuJoCo's multi-point convex collision (the `multiccd` flag): a pad on a mesh face touches
  /// it at several points, not the single point of the default convex collider.
  bool multi_point_convex = true;
  double table_friction = 0.3;       ///< object against the table (the larger of two geoms' values is used)

  /// Throws UsageError naming the field whose value is out of range.
  void validate() const;
};

}  // namespace fewgrasp::physics
