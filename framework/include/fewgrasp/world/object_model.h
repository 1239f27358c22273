#pragma once
/// @file Objects built from parts: 2-D outlines extruded with a height profile (immutable).
///
/// Object frame: origin at the object's reference point on the table, x along the object's
/// main axis, z up, metres. An ObjectModel never changes once built; where it lies in a scene
/// is a world::PlacedObject.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace fewgrasp::world {

/// Surface pattern of a part, evaluated in the part's object-frame coordinates.
enum class Texture { Solid, TwoTone, Stripes, Dots, Noise };
/// "solid", "two_tone", "stripes", "dots", "noise".
std::string toString(Texture texture);

/// How a part looks: a pattern of two colours (R-G-B).
struct Appearance {
  Texture texture = Texture::Solid;
  cv::Vec3b primary{200, 200, 200};
  cv::Vec3b secondary{90, 90, 90};
  double period_m = 0.01;      ///< stripe / dot spacing, noise feature size
  double stripe_angle_rad = 0; ///< stripe direction in the object frame
  std::uint32_t pattern_seed = 0;  ///< for Noise (hash seed)
};

/// The shape of a part's top over its outline. Cross-sections shrink with height as follows.
enum class ProfileKind {
  Prism,     ///< vertical walls, flat top at height (a box, a block)
  Dome,      ///< cross-section shrinks towards the centroid like an ellipsoid cap (fruit, bulb)
  CylinderX, ///< a cylinder lying along the part's x axis: shrinks across y only (bottle)
};

/// A part's vertical extent: from its bottom (above the object's base) to its top.
struct HeightProfile {
  ProfileKind kind = ProfileKind::Prism;
  double bottom_m = 0.0;  ///< above the object's base (a wing sits higher than a wheel)
  double height_m = 0.02; ///< thickness from bottom to top
};

/// One rigid part: outline (counter-clockwise polygon in the object frame, seen from above).
struct Part {
  std::string name;
  std::vector<Eigen::Vector2d> outline;
  HeightProfile profile;
  double density_kg_m3 = 500.0;
  double friction = 0.6;   ///< Coulomb coefficient against a rubber finger pad
  bool fragile = false;    ///< squeezing it breaks it (feathers, glass)
  Appearance appearance;

  double area() const;                 ///< outline area (m^2)
  Eigen::Vector2d centroid() const;    ///< outline centroid
  /// Volume of the extruded profile (m^3): area * height * {1, 2/3, pi/4} for the profiles.
  double volume() const;
  double mass() const { return volume() * density_kg_m3; }
  /// Height of the top surface above the object's base at object-frame point p, or nullopt
  /// if p is outside the outline.
  std::optional<double> topAt(const Eigen::Vector2d& p) const;
  /// The outline of the horizontal cross-section at height fraction f in [0, 1] of the part.
  std::vector<Eigen::Vector2d> crossSection(double f) const;
};

/// A grasping point a person would demonstrate, in the object frame.
struct DesignatedPoint {
  std::string part;                   ///< the part it lies on
  Eigen::Vector2d position{0, 0};     ///< object frame (m)
  double closing_angle_rad = 0;       ///< direction the fingers close, object frame
  double width_m = 0.04;              ///< gripper opening for this grasp
  /// The part is round here: every closing angle is as good (a ball, a cork).
  bool any_angle = false;
  /// The object looks the same turned by 360°/n about its origin (2 for the box, 4 for the
  /// square hole block), so this grasp turned with it is just as good and no picture can tell
  /// the turns apart: the labels hold all n of them (see pointGrasps). 1: no such symmetry.
  int symmetry_order = 1;
  /// A second point p2 for pose-relevant (two-point) tasks, e.g. the bottle's head.
  std::optional<Eigen::Vector2d> second_point;
  std::string why;                    ///< one line: why here ("the feathers are fragile")
};

/// An object instance: family, parts and designated grasping points. Immutable.
struct ObjectModel {
  std::string id;      ///< unique in a catalogue ("hammer_007")
  std::string family;
  std::vector<Part> parts;
  std::vector<DesignatedPoint> points;

  double mass() const;
  Eigen::Vector2d centreOfMass() const;  ///< xy in the object frame
  double height() const;                 ///< top of the highest part above the base
  /// Largest distance of an outline vertex from the object origin.
  double radius() const;
  /// Centre of the bounding box of every outline (object frame); objects are placed by it.
  Eigen::Vector2d extentCentre() const;
  /// Size of that bounding box along the object's own x and y axes (m).
  Eigen::Vector2d extentSize() const;
  /// Largest distance of an outline vertex from extentCentre().
  double extentRadius() const;
  /// Index of a part by name; -1 if none.
  int partIndex(const std::string& name) const;
  /// Throws UsageError if a point names a missing part, lies off it, or its width is not
  /// positive. Builders call it, so a family bug is found at once.
  void validate() const;
};

}  // namespace fewgrasp::world
