#pragma once
/// @file Which end of an elongated object is its head (a bottle's neck, a mug's opening, a
/// peg's tip), from what the camera sees of it lying down, not from the decoder's p2.
///
/// The two-point decoder's p2 says which end is the head, and it is sometimes at the wrong
/// end: a bottle or mug stood on its head, a peg pushed knob first. Two cues a depth and RGB
/// camera have decide it instead where they are clear:
///  - width, in depth: a bottle's neck and cap are about half as wide as its body, a peg's
///    tip is narrower than the knob at its other end. The outline's widths over the outer part
///    of each end are compared; the narrower end is the head when it is clearly narrower.
///  - a rim band, in colour: a mug lying on its side is as wide at its opening as at its
///    foot, and its round body hides the opening from above; what shows is the rim, a band at
///    the open end whose colour differs from the body next to it, where the foot's end is the
///    body's own colour; on a patterned body (stripes, dots) that may share the rim's colour,
///    the rim is the end's band of one colour where the other end shows the pattern. Used only when the widths do not decide (a peg's knob is such a band
///    at the end that is *not* the tip, so insertion does not use it).
/// Where neither cue is clear the decoder's end is kept.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace fewgrasp::execution {

/// Which cues decide the head's end, and how clear they must be.
struct HeadEndOptions {
  bool by_width = false;  ///< the clearly narrower end is the head (bottle neck, peg tip)
  bool by_band = false;   ///< else the end with a band of another colour is the head (mug rim)
  /// The ends' widths are taken over this fraction of the object's length from each end ...
  double end_window_fraction = 0.2;
  /// ... and an end is the narrower one when its width is at most this times the other's.
  double narrow_ratio = 0.9;
  double band_length_m = 0.004;      ///< the band read at each end: this long, ...
  double band_inset_m = 0.0015;      ///< ... starting this far in from the end (edge pixels mix with the table)
  double body_gap_m = 0.004;         ///< the body next to it read from this far beyond the band ...
  double body_length_m = 0.007;      ///< ... over this length
  double min_band_contrast = 45.0;   ///< RGB distance between a head's band and the body next to it
  double band_contrast_ratio = 2.5;   ///< the head's band contrasts at least this many times the other end's ...
  /// ... and this many times the body's own colour changes over the same distance (stripes, dots).
  double band_over_body_ratio = 1.6;
  /// Else (a patterned body that shares the rim's colour) the end whose band is of one colour
  /// (at least this share of its pixels within `band_uniform_rgb` of its median) ...
  double uniform_band_fraction = 0.9;
  /// ... where the other end's is not (at most this share) is the head.
  double mixed_band_fraction = 0.7;
  double band_uniform_rgb = 30.0;
  double band_half_width_fraction = 0.3;  ///< colours are read this close to the midline (fraction of the width) ...
  /// ... and this high at least (fraction of the top's height): an end face the camera sees
  /// obliquely is shaded darker and is no band.
  double band_min_height_fraction = 0.85;
};

/// One pixel of the object's outline: along-axis t and across-axis s (m, from the outline's
/// middle), its height and its colour.
struct OutlineSample {
  double t = 0, s = 0;
  double z = 0;  ///< height of the surface there (m)
  cv::Vec3f colour;
};

/// What the cues say.
struct HeadEnd {
  int side = 0;           ///< +1: the head is at the +t end; -1: at the -t end; 0: no cue is clear
  std::string cue;        ///< "width" or "rim band" (empty when side is 0)
  double width_plus = 0, width_minus = 0;        ///< the ends' widths (m)
  double contrast_plus = -1, contrast_minus = -1;  ///< the ends' band contrasts (RGB; -1 not read)
  double body_variation = -1;  ///< the body's own colour changes over the same distance (RGB; -1 not read)
  double uniformity_plus = -1, uniformity_minus = -1;  ///< share of each end's band of one colour (-1 not read)
  std::string reason;     ///< one line with the numbers
};

/// The head's end of an outline from `-half_length` to `+half_length` along its axis, from its
/// cross-sections (`section_t`, `section_width`, m) and, for the band cue, its pixels.
HeadEnd headEndSeen(const std::vector<double>& section_t, const std::vector<double>& section_width,
                    const std::vector<OutlineSample>& samples, double half_length, const HeadEndOptions& options);

}  // namespace fewgrasp::execution
