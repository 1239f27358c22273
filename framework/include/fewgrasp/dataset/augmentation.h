#pragma once
/// @file Training augmentation on images and labels together (paper §IV-A; torch-free).
///
/// Geometric changes (translation, rotation, flip, 90-degree turns, zoom) move the RGB, depth
/// and masks with one affine map and carry every grasp label with it: positions are mapped,
/// closing directions are mapped (a flip mirrors them), widths scale with the zoom.
/// Photometric changes (brightness, per-channel gain, channel permutation) touch RGB only.
/// Swapping o1/o2 exchanges the branch of the two targets.
///
/// The camera model of an augmented example is left as it was: augmented images are for
/// learning only and must not be converted to robot coordinates.
#include <opencv2/core.hpp>

#include "fewgrasp/core/random.h"
#include "fewgrasp/dataset/dataset.h"

namespace fewgrasp::dataset {

/// Ranges from which Augmenter draws; every change is off when its range is zero / false.
struct AugmentationOptions {
  double max_translation_px = 40.0;  ///< uniform shift in [-t, t] along u and v
  double max_rotation_deg = 20.0;    ///< uniform small rotation about the image centre
  double max_zoom = 0.0;             ///< scale uniform in [1 - z, 1 + z] (widths scale too)
  bool right_angles = true;          ///< then one of 0/90/180/270 degree turns, uniformly
  bool flips = true;                 ///< horizontal / vertical flip, each with probability 1/2
  double max_brightness = 0.2;       ///< RGB scaled by uniform [1 - b, 1 + b]
  double max_channel_gain = 0.1;     ///< each channel scaled by uniform [1 - g, 1 + g]
  bool permute_channels = true;      ///< random R-G-B permutation (colour augmentation)
  double swap_probability = 0.5;     ///< probability of exchanging o1 and o2
  /// Draws that would put a target's demonstrated grasp within this margin of the image edge
  /// (or off its mask) are redrawn, up to max_attempts, then the geometric part is dropped.
  double keep_inside_margin_px = 8.0;
  int max_attempts = 10;
  /// Throws InputError naming the option, its value and the constraint it breaks.
  void validate() const;
};

/// A 2x3 affine map of pixel coordinates plus whether it mirrors (det < 0).
struct PixelTransform {
  cv::Matx23d forward = cv::Matx23d(1, 0, 0, 0, 1, 0);
  /// The map from image centre-relative rotation/flip/translation/zoom described above.
  static PixelTransform compose(cv::Size size, double translate_u, double translate_v,
                                double rotation_deg, double zoom, int quarter_turns,
                                bool flip_u, bool flip_v);
  cv::Point2d apply(cv::Point2d p) const;
  /// Maps a grasp: position through the map, closing direction through its linear part
  /// (wrapped to [0, 180)), width scaled by the map's scale.
  PlanarGrasp apply(const PlanarGrasp& g) const;
  double scale() const;
};

/// Warps an example's images and labels with `t` (nearest-neighbour for depth and masks,
/// bilinear for RGB; borders replicate the image edge, masks fill with 0). Labels whose point
/// leaves the image are kept (check with insideImage) so callers can decide.
ExampleData warpExample(const ExampleData& example, const PixelTransform& t);
/// RGB-only changes: multiply by `brightness` and per-channel `gains`, then reorder channels
/// so that output channel c is input channel permutation[c]. Saturates to [0, 255].
void adjustColour(cv::Mat& rgb, double brightness, const cv::Vec3d& gains, const cv::Vec3i& permutation);
/// Exchanges the branches of o1 and o2 (no-op for an absent one).
void swapTargets(ExampleData& example);
/// True if p lies at least `margin` pixels inside an image of `size`.
bool insideImage(cv::Point2d p, cv::Size size, double margin = 0.0);

/// Draws random augmentations with an Rng; same Rng state, same result.
class Augmenter {
 public:
  explicit Augmenter(AugmentationOptions options);
  const AugmentationOptions& options() const { return options_; }
  /// One augmented copy of `example`.
  ExampleData apply(const ExampleData& example, Rng& rng) const;

 private:
  AugmentationOptions options_;
};

}  // namespace fewgrasp::dataset
