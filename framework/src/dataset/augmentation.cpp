#include "fewgrasp/dataset/augmentation.h"

#include <cmath>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/error.h"

namespace fewgrasp::dataset {

void AugmentationOptions::validate() const {
  std::ostringstream s;
  auto check = [&](const char* name, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi)) s << "augmentation." << name << " = " << v << "; expected a value in [" << lo << ", " << hi << "]; ";
  };
  check("max_translation_px", max_translation_px, 0, 1e4);
  check("max_rotation_deg", max_rotation_deg, 0, 180);
  check("max_zoom", max_zoom, 0, 0.9);
  check("max_brightness", max_brightness, 0, 1);
  check("max_channel_gain", max_channel_gain, 0, 1);
  check("swap_probability", swap_probability, 0, 1);
  check("keep_inside_margin_px", keep_inside_margin_px, 0, 1e4);
  if (max_attempts < 1) s << "augmentation.max_attempts = " << max_attempts << "; expected at least 1; ";
  const auto m = s.str();
  if (!m.empty()) throw InputError(m.substr(0, m.size() - 2));
}

PixelTransform PixelTransform::compose(cv::Size size, double tu, double tv, double rotation_deg, double zoom,
                                       int quarter_turns, bool flip_u, bool flip_v) {
  // Counter-clockwise as seen (v points down): (du, dv) -> (du c + dv s, -du s + dv c).
  auto rot = [](double deg) {
    const double a = deg * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
    return cv::Matx22d(c, s, -s, c);
  };
  const int q = ((quarter_turns % 4) + 4) % 4;
  const cv::Matx22d quarter = q == 0 ? cv::Matx22d(1, 0, 0, 1)
                              : q == 1 ? cv::Matx22d(0, 1, -1, 0)
                              : q == 2 ? cv::Matx22d(-1, 0, 0, -1)
                                       : cv::Matx22d(0, -1, 1, 0);
  const cv::Matx22d flip(flip_u ? -1 : 1, 0, 0, flip_v ? -1 : 1);
  const cv::Matx22d A = flip * quarter * (rot(rotation_deg) * zoom);
  const cv::Vec2d c((size.width - 1) / 2.0, (size.height - 1) / 2.0);
  const cv::Vec2d b = c + cv::Vec2d(tu, tv) - A * c;
  PixelTransform t;
  t.forward = cv::Matx23d(A(0, 0), A(0, 1), b[0], A(1, 0), A(1, 1), b[1]);
  return t;
}

cv::Point2d PixelTransform::apply(cv::Point2d p) const {
  return {forward(0, 0) * p.x + forward(0, 1) * p.y + forward(0, 2), forward(1, 0) * p.x + forward(1, 1) * p.y + forward(1, 2)};
}

double PixelTransform::scale() const {
  return std::sqrt(std::abs(forward(0, 0) * forward(1, 1) - forward(0, 1) * forward(1, 0)));
}

PlanarGrasp PixelTransform::apply(const PlanarGrasp& g) const {
  PlanarGrasp out = g;
  const cv::Point2d p = apply(cv::Point2d(g.x, g.y));
  out.x = p.x;
  out.y = p.y;
  const double a = g.angle_deg * M_PI / 180.0;
  const double du = std::cos(a), dv = -std::sin(a);
  const double eu = forward(0, 0) * du + forward(0, 1) * dv, ev = forward(1, 0) * du + forward(1, 1) * dv;
  out.angle_deg = wrapGraspAngleDeg(std::atan2(-ev, eu) * 180.0 / M_PI);
  out.width_px = g.width_px * scale();
  return out;
}

bool insideImage(cv::Point2d p, cv::Size size, double margin) {
  return p.x >= margin && p.y >= margin && p.x <= size.width - 1 - margin && p.y <= size.height - 1 - margin;
}

namespace {

void warpLabel(GraspLabel& g, const PixelTransform& t) {
  g.grasp = t.apply(g.grasp);
  if (g.second_point_px) {
    const cv::Point2d p = t.apply(cv::Point2d(g.second_point_px->x(), g.second_point_px->y()));
    g.second_point_px = Eigen::Vector2d(p.x, p.y);
  }
}

}  // namespace

ExampleData warpExample(const ExampleData& e, const PixelTransform& t) {
  ExampleData out = e;
  // The copy shares pixel buffers with `e`; warping into a shared buffer would read pixels it
  // has already overwritten (cv::warpAffine does not work in place), so start from empty ones.
  out.image.rgb = cv::Mat();
  out.image.depth = cv::Mat();
  const cv::Size size = e.image.rgb.size();
  const cv::Mat M(t.forward);
  cv::warpAffine(e.image.rgb, out.image.rgb, M, size, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  if (!e.image.depth.empty())
    cv::warpAffine(e.image.depth, out.image.depth, M, size, cv::INTER_NEAREST, cv::BORDER_REPLICATE);
  for (auto& o : out.objects) {
    if (!o.mask.empty()) {
      cv::Mat m;
      cv::warpAffine(o.mask, m, M, size, cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(0));
      o.mask = m;
    }
    for (auto& g : o.grasps) warpLabel(g, t);
    for (auto& g : o.target_grasps) warpLabel(g, t);
    for (auto& g : o.good_grasps) warpLabel(g, t);
  }
  return out;
}

void adjustColour(cv::Mat& rgb, double brightness, const cv::Vec3d& gains, const cv::Vec3i& perm) {
  if (rgb.type() != CV_8UC3) throw UsageError("adjustColour: expected a CV_8UC3 image");
  for (int c = 0; c < 3; ++c)
    if (perm[c] < 0 || perm[c] > 2) throw UsageError("adjustColour: permutation entries must be 0, 1 or 2");
  for (int v = 0; v < rgb.rows; ++v) {
    auto* px = rgb.ptr<cv::Vec3b>(v);
    for (int u = 0; u < rgb.cols; ++u) {
      const cv::Vec3b in = px[u];
      for (int c = 0; c < 3; ++c) px[u][c] = cv::saturate_cast<uchar>(in[perm[c]] * brightness * gains[perm[c]]);
    }
  }
}

void swapTargets(ExampleData& e) {
  for (auto& o : e.objects) {
    if (o.branch == 0) o.branch = 1;
    else if (o.branch == 1) o.branch = 0;
  }
}

Augmenter::Augmenter(AugmentationOptions options) : options_(options) { options_.validate(); }

namespace {

bool labelsUsable(const ExampleData& e, double margin) {
  const cv::Size size = e.image.rgb.size();
  for (const auto& o : e.objects) {
    if (o.branch < 0 || o.target_grasps.empty()) continue;
    const auto& g = o.target_grasps.front().grasp;
    if (!insideImage({g.x, g.y}, size, margin)) return false;
    if (!o.mask.empty()) {
      const int u = int(std::lround(g.x)), v = int(std::lround(g.y));
      if (o.mask.at<std::uint8_t>(v, u) == 0) return false;
    }
  }
  return true;
}

}  // namespace

ExampleData Augmenter::apply(const ExampleData& e, Rng& rng) const {
  const auto& o = options_;
  const cv::Size size = e.image.rgb.size();
  ExampleData out;
  bool ok = false;
  for (int attempt = 0; attempt < o.max_attempts && !ok; ++attempt) {
    const double tu = rng.uniform(-o.max_translation_px, o.max_translation_px);
    const double tv = rng.uniform(-o.max_translation_px, o.max_translation_px);
    const double rot = rng.uniform(-o.max_rotation_deg, o.max_rotation_deg);
    const double zoom = 1.0 + rng.uniform(-o.max_zoom, o.max_zoom);
    const int quarter = o.right_angles ? int(rng.integer(0, 3)) : 0;
    const bool fu = o.flips && rng.bernoulli(0.5), fv = o.flips && rng.bernoulli(0.5);
    out = warpExample(e, PixelTransform::compose(size, tu, tv, rot, zoom, quarter, fu, fv));
    ok = labelsUsable(out, o.keep_inside_margin_px);
  }
  if (!ok) {
    // Every draw pushed a target out: keep the geometry, still vary colour (on a copy of the
    // pixels, since adjustColour works in place; a warped image already has its own buffer).
    out = e;
    out.image.rgb = e.image.rgb.clone();
  }
  const double b = 1.0 + rng.uniform(-o.max_brightness, o.max_brightness);
  cv::Vec3d gains;
  for (int c = 0; c < 3; ++c) gains[c] = 1.0 + rng.uniform(-o.max_channel_gain, o.max_channel_gain);
  cv::Vec3i perm(0, 1, 2);
  if (o.permute_channels) {
    const auto p = rng.permutation(3);
    perm = cv::Vec3i(int(p[0]), int(p[1]), int(p[2]));
  }
  adjustColour(out.image.rgb, b, gains, perm);
  if (rng.bernoulli(o.swap_probability)) swapTargets(out);
  return out;
}

}  // namespace fewgrasp::dataset
