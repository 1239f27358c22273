#pragma once
/// @file Top-down RGB-D rendering of a Scene with correct occlusion, and optional sensor noise.
///
/// Each part is cut into horizontal slices (its cross-sections at several heights); every
/// slice is projected through the camera and filled into a slice-index buffer in order of
/// increasing height. For a camera above the table looking down, the highest surface along a
/// ray is the nearest one, so this painter's order is a z-buffer, walls included. A second
/// pass shades each pixel from its slice (texture in object coordinates, depth from the
/// ray-plane intersection).
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "fewgrasp/core/camera.h"
#include "fewgrasp/core/random.h"
#include "fewgrasp/core/rgbd_image.h"
#include "fewgrasp/world/scene.h"

namespace fewgrasp::world {

/// The fixed default camera of fewgrasp: 448x448, fx = fy = 680, principal point at the
/// centre, at (0.45, 0, 0.60) in the UR5 base frame looking straight down, image top away
/// from the robot (camera x = robot -y, camera y = robot -x, camera z = robot -z).
CameraModel defaultCamera();
/// A top-down camera of any size and focal length at a robot-frame position, same axes.
CameraModel topDownCamera(int width, int height, double fx, double fy, double cx, double cy,
                          const Eigen::Vector3d& position);

/// Environmental noise (paper §IV-A "shadows and depth noise"); all off by default.
struct NoiseOptions {
  bool shadows = false;             ///< objects cast soft offset shadows on what lies below
  double shadow_strength = 0.45;    ///< fraction of light removed in full shadow
  double depth_noise_m = 0.0;       ///< Gaussian depth noise, standard deviation
  double depth_hole_fraction = 0.0; ///< share of pixels with no depth reading (0), in blobs
  double lighting = 0.0;            ///< amplitude of global gain and gradient changes
  bool background_change = false;   ///< a different table colour and texture
  bool enabled() const;
  /// Throws InputError naming the option, value and range if out of range.
  void validate() const;
};

/// How much of an object the camera sees.
struct ObjectVisibility {
  int visible_px = 0;    ///< pixels of the instance map showing it
  int footprint_px = 0;  ///< pixels its top would cover if nothing were in front of it
  double fraction() const { return footprint_px ? double(visible_px) / footprint_px : 0.0; }
};

/// What render() produces.
struct RenderResult {
  RgbdImage image;        ///< rgb CV_8UC3, depth CV_32FC1 metres
  cv::Mat instances;      ///< CV_8UC1: scene object index + 1 per pixel, 0 = table
  std::vector<ObjectVisibility> visibility;  ///< per scene object
};

/// Draws scenes through one camera. Immutable and thread safe: every call allocates its own
/// buffers.
class Renderer {
 public:
  /// Throws InputError if the camera does not look down at the table (optical axis with a
  /// negative robot-z component and its centre above z = 0.2 m).
  explicit Renderer(CameraModel camera);
  const CameraModel& camera() const { return camera_; }
  /// Renders `scene`. `noise_rng` is used only when noise is enabled. At most 254 objects.
  RenderResult render(const Scene& scene, const NoiseOptions& noise, Rng& noise_rng) const;
  RenderResult render(const Scene& scene) const;

 private:
  CameraModel camera_;
};

}  // namespace fewgrasp::world
