#include "fewgrasp/execution/head_end.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace fewgrasp::execution {
namespace {

// The width of one end: the second largest cross-section within `window` of it (the largest
// alone may be one noisy row; a bottle's cap or a peg's knob is several sections long).
double endWidth(const std::vector<double>& t, const std::vector<double>& w, double from, double to) {
  std::vector<double> in;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from && t[i] <= to) in.push_back(w[i]);
  if (in.empty()) return 0;
  std::sort(in.begin(), in.end(), std::greater<>());
  return in.size() > 1 ? in[1] : in[0];
}

// Per-channel median colour of the samples with t in [from, to] near the midline and at least
// min_z high; false if too few.
bool medianColour(const std::vector<OutlineSample>& samples, double from, double to, double max_s, double min_z,
                  cv::Vec3f& out) {
  std::vector<float> ch[3];
  for (const auto& p : samples)
    if (p.t >= from && p.t <= to && std::abs(p.s) <= max_s && p.z >= min_z)
      for (int k = 0; k < 3; ++k) ch[k].push_back(p.colour[k]);
  if (ch[0].size() < 4) return false;
  for (int k = 0; k < 3; ++k) {
    std::nth_element(ch[k].begin(), ch[k].begin() + ch[k].size() / 2, ch[k].end());
    out[k] = ch[k][ch[k].size() / 2];
  }
  return true;
}

// How much the band at one end differs in colour from the body next to it; -1 if unread.
// `sign` is +1 for the +t end, -1 for the -t end.
double bandContrast(const std::vector<OutlineSample>& samples, double half_length, int sign, double max_s,
                    double min_z, const HeadEndOptions& o) {
  const double band_in = half_length - o.band_inset_m, band_out = band_in - o.band_length_m;
  const double body_in = band_out - o.body_gap_m, body_out = body_in - o.body_length_m;
  if (body_out <= 0) return -1;  // too short to have a band and a body at each end
  cv::Vec3f band, body;
  auto range = [&](double a, double b, cv::Vec3f& c) {  // a > b, distances from the middle
    return sign > 0 ? medianColour(samples, b, a, max_s, min_z, c) : medianColour(samples, -a, -b, max_s, min_z, c);
  };
  if (!range(band_in, band_out, band) || !range(body_in, body_out, body)) return -1;
  return double(cv::norm(band - body));
}

// The share of the band's pixels at one end (near the midline, on top) within
// `band_uniform_rgb` of the band's median colour: 1 for a band of one colour; -1 if unread.
double bandUniformity(const std::vector<OutlineSample>& samples, double half_length, int sign, double max_s,
                      double min_z, const HeadEndOptions& o) {
  const double band_in = half_length - o.band_inset_m, band_out = band_in - o.band_length_m;
  const double from = sign > 0 ? band_out : -band_in, to = sign > 0 ? band_in : -band_out;
  cv::Vec3f median;
  if (!medianColour(samples, from, to, max_s, min_z, median)) return -1;
  int in = 0, near = 0;
  for (const auto& p : samples)
    if (p.t >= from && p.t <= to && std::abs(p.s) <= max_s && p.z >= min_z) {
      ++in;
      if (cv::norm(p.colour - median) <= o.band_uniform_rgb) ++near;
    }
  return in ? double(near) / in : -1;
}

// How much the body's own colour varies between places as far apart as a band and the body
// next to it (stripes, dots, a two-tone split): the 75th percentile of the differences over
// the middle of the body, clear of both ends' bands; -1 if too short to say.
double bodyVariation(const std::vector<OutlineSample>& samples, double half_length, double max_s, double min_z,
                     const HeadEndOptions& o) {
  const double spacing = 0.5 * o.band_length_m + o.body_gap_m + 0.5 * o.body_length_m;
  const double clear = o.band_inset_m + o.band_length_m + o.body_gap_m + o.body_length_m;
  const double bin = 0.002;
  std::vector<cv::Vec3f> colour;
  std::vector<bool> seen;
  for (double t = -half_length + clear; t + bin <= half_length - clear; t += bin) {
    cv::Vec3f c;
    seen.push_back(medianColour(samples, t, t + bin, max_s, min_z, c));
    colour.push_back(c);
  }
  const std::size_t k = std::size_t(std::lround(spacing / bin));
  std::vector<double> d;
  for (std::size_t i = 0; i + k < colour.size(); ++i)
    if (seen[i] && seen[i + k]) d.push_back(double(cv::norm(colour[i] - colour[i + k])));
  if (d.size() < 3) return -1;
  std::sort(d.begin(), d.end());
  return d[std::size_t(0.75 * double(d.size() - 1))];
}

}  // namespace

HeadEnd headEndSeen(const std::vector<double>& section_t, const std::vector<double>& section_width,
                    const std::vector<OutlineSample>& samples, double half_length, const HeadEndOptions& o) {
  HeadEnd h;
  const double window = o.end_window_fraction * 2 * half_length;
  h.width_plus = endWidth(section_t, section_width, half_length - window, half_length);
  h.width_minus = endWidth(section_t, section_width, -half_length, -half_length + window);
  std::string widths = fmt::format("ends {:.0f} and {:.0f} mm wide", h.width_plus * 1000, h.width_minus * 1000);
  if (o.by_width && h.width_plus > 0 && h.width_minus > 0) {
    if (h.width_plus <= o.narrow_ratio * h.width_minus) h.side = +1;
    else if (h.width_minus <= o.narrow_ratio * h.width_plus) h.side = -1;
    if (h.side != 0) {
      h.cue = "width";
      h.reason = fmt::format("the narrower end is the head ({})", widths);
      return h;
    }
  }
  if (o.by_band) {
    std::vector<double> sorted = section_width;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double max_s = sorted.empty() ? 0.0 : o.band_half_width_fraction * sorted[sorted.size() / 2];
    std::vector<double> z;
    for (const auto& p : samples) z.push_back(p.z);
    double top = 0;
    if (!z.empty()) {
      std::nth_element(z.begin(), z.begin() + std::ptrdiff_t(0.95 * double(z.size() - 1)), z.end());
      top = z[std::size_t(0.95 * double(z.size() - 1))];
    }
    const double min_z = o.band_min_height_fraction * top;
    h.contrast_plus = bandContrast(samples, half_length, +1, max_s, min_z, o);
    h.contrast_minus = bandContrast(samples, half_length, -1, max_s, min_z, o);
    h.body_variation = bodyVariation(samples, half_length, max_s, min_z, o);
    const double hi = std::max(h.contrast_plus, h.contrast_minus), lo = std::min(h.contrast_plus, h.contrast_minus);
    // The band must stand out from the other end's and from the body's own pattern.
    if (lo >= 0 && h.body_variation >= 0 && hi >= o.min_band_contrast &&
        hi >= o.band_contrast_ratio * std::max(lo, 1.0) && hi >= o.band_over_body_ratio * h.body_variation) {
      h.side = h.contrast_plus > h.contrast_minus ? +1 : -1;
      h.cue = "rim band";
      h.reason = fmt::format("the end with a band of another colour is the head (band contrasts {:.0f} and {:.0f}, "
                             "the body's own {:.0f}; {})",
                             h.contrast_plus, h.contrast_minus, h.body_variation, widths);
      return h;
    }
    // A patterned body (stripes, dots) may share the rim's colour; the rim is still one
    // colour all across, where the body's end shows its pattern.
    h.uniformity_plus = bandUniformity(samples, half_length, +1, max_s, min_z, o);
    h.uniformity_minus = bandUniformity(samples, half_length, -1, max_s, min_z, o);
    const double u_hi = std::max(h.uniformity_plus, h.uniformity_minus);
    const double u_lo = std::min(h.uniformity_plus, h.uniformity_minus);
    const std::string numbers =
        fmt::format("{}; band contrasts {:.0f} and {:.0f}, the body's own {:.0f}; bands {:.0f} % and {:.0f} % of one colour",
                    widths, h.contrast_plus, h.contrast_minus, h.body_variation, 100 * h.uniformity_plus,
                    100 * h.uniformity_minus);
    if (u_lo >= 0 && u_hi >= o.uniform_band_fraction && u_lo <= o.mixed_band_fraction) {
      h.side = h.uniformity_plus > h.uniformity_minus ? +1 : -1;
      h.cue = "rim band";
      h.reason = fmt::format("the end with a band of one colour is the head ({})", numbers);
      return h;
    }
    h.reason = fmt::format("no end is clearly the head ({})", numbers);
    return h;
  }
  h.reason = fmt::format("no end is clearly the head ({})", widths);
  return h;
}

}  // namespace fewgrasp::execution
