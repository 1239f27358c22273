#include "template_match_policy.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/error.h"

namespace fewgrasp::template_match {

plugin::ParamSchema TemplateMatchPolicy::schema() {
  plugin::ParamSchema s;
  s.integer("rotations", 16, "template orientations tried over the full turn").range(1, 360);
  s.number("scale", 0.5, "images are matched at this scale, for speed").range(0.1, 1.0);
  s.number("crop_margin_px", 6.0, "margin added around the support mask's bounding box (px)").range(0, 200);
  s.number("crop_size_px", 96.0, "side of the square crop around the grasp when no mask is given (px)").range(8, 1000);
  s.number("height_weight", 10.0, "weight of the height-above-table channel (per metre)").range(0, 1000);
  s.number("width_scale_px", 150.0, "width channel = opening in image pixels / this").range(1, 10000);
  s.number("default_width_px", 64.0, "opening used when a demonstration gives only the location").range(1, 1000);
  s.integer("branches", 2, "object branches (o1, o2)").range(1, 8);
  return s;
}

TemplateMatchPolicy::TemplateMatchPolicy(const plugin::Params& p) {
  o_.rotations = p.get<int>("rotations");
  o_.scale = p.get<double>("scale");
  o_.crop_margin_px = p.get<double>("crop_margin_px");
  o_.crop_size_px = p.get<double>("crop_size_px");
  o_.height_weight = p.get<double>("height_weight");
  o_.width_scale_px = p.get<double>("width_scale_px");
  o_.default_width_px = p.get<double>("default_width_px");
  branches_ = p.get<int>("branches");
}

PolicyInfo TemplateMatchPolicy::info() const {
  PolicyInfo i;
  i.encoding = MapEncoding::QualityAngleWidth;
  i.branches = branches_;
  i.needs_support = true;
  return i;
}

cv::Mat matchingImage(const RgbdImage& image, double scale, double height_weight) {
  image.validate();
  cv::Mat rgb;
  image.rgb.convertTo(rgb, CV_32FC3, 1.0 / 255.0);
  cv::Mat height = cv::Mat::zeros(image.rgb.size(), CV_32FC1);
  if (!image.depth.empty()) {
    cv::Mat valid = image.depth > 0.f;
    std::vector<float> vals;
    for (int y = 0; y < image.depth.rows; y += 2)
      for (int x = 0; x < image.depth.cols; x += 2)
        if (image.depth.at<float>(y, x) > 0) vals.push_back(image.depth.at<float>(y, x));
    if (!vals.empty()) {
      // The table fills most of a top-down view: its depth is the median reading.
      std::nth_element(vals.begin(), vals.begin() + vals.size() / 2, vals.end());
      const float table = vals[vals.size() / 2];
      cv::subtract(cv::Scalar(table), image.depth, height);
      cv::max(height, 0.0, height);
      height.setTo(0.0, ~valid);
      height *= height_weight;
    }
  }
  std::vector<cv::Mat> ch;
  cv::split(rgb, ch);
  ch.push_back(height);
  cv::Mat four;
  cv::merge(ch, four);
  if (scale != 1.0) cv::resize(four, four, cv::Size(), scale, scale, cv::INTER_AREA);
  return four;
}

Template makeTemplate(const RgbdImage& image, const DemonstratedGrasp& demo, const MatchOptions& o) {
  const cv::Rect bounds(0, 0, image.width(), image.height());
  cv::Rect box;
  cv::Mat mask;
  if (!demo.mask.empty() && cv::countNonZero(demo.mask) > 0) {
    box = cv::boundingRect(demo.mask);
    const int m = int(std::lround(o.crop_margin_px));
    box = cv::Rect(box.x - m, box.y - m, box.width + 2 * m, box.height + 2 * m) & bounds;
    mask = demo.mask(box) > 0;
  } else {
    const int half = int(std::lround(o.crop_size_px / 2));
    box = cv::Rect(int(std::lround(demo.grasp.x)) - half, int(std::lround(demo.grasp.y)) - half, 2 * half, 2 * half) & bounds;
    mask = cv::Mat::zeros(box.size(), CV_8UC1);
    cv::circle(mask, cv::Point(box.width / 2, box.height / 2), std::min(box.width, box.height) / 2, cv::Scalar(255), -1);
  }
  if (box.width < 2 || box.height < 2)
    throw InputError("template_match: the demonstration at (" + std::to_string(demo.grasp.x) + ", " +
                     std::to_string(demo.grasp.y) + ") leaves no crop inside the support image");
  Template t;
  const cv::Mat full = matchingImage(image, 1.0, o.height_weight);
  cv::resize(full(box), t.image, cv::Size(), o.scale, o.scale, cv::INTER_AREA);
  cv::resize(mask, t.mask, t.image.size(), 0, 0, cv::INTER_NEAREST);
  // Offset of the grasp from the crop centre, in working pixels (pixel centres scale as (p + 0.5) s - 0.5).
  const double cx = box.x + (box.width - 1) / 2.0, cy = box.y + (box.height - 1) / 2.0;
  t.grasp_offset = cv::Point2d((demo.grasp.x - cx) * o.scale, (demo.grasp.y - cy) * o.scale);
  t.angle_deg = demo.pose_known ? demo.grasp.angle_deg : 0.0;
  t.width_px = demo.pose_known && demo.grasp.width_px > 0 ? demo.grasp.width_px : o.default_width_px;
  return t;
}

void TemplateMatchPolicy::adapt(const SupportSet& support) {
  support.validate();
  branches_ = std::max(branches_, support.branches());
  templates_.assign(branches_, {});
  for (const SupportExample& ex : support.examples)
    for (std::size_t b = 0; b < ex.targets.size(); ++b)
      if (ex.targets[b]) templates_[b].push_back(makeTemplate(ex.image, *ex.targets[b], o_));
}

void TemplateMatchPolicy::reset() { templates_.clear(); }

namespace {

/// For every placement of `mask` (top-left corner) inside `image`, the mask-weighted sum over
/// channels of (I - masked mean of I)^2: the image energy that normalised cross-correlation
/// divides by. Computed in double precision because it is a difference of large sums.
cv::Mat maskedEnergy(const cv::Mat& image, const cv::Mat& mask, cv::Size placements) {
  cv::Mat kernel = mask > 0;
  kernel.convertTo(kernel, CV_64F, 1.0 / 255.0);
  const double n = cv::sum(kernel)[0];
  cv::Mat energy = cv::Mat::zeros(placements, CV_64F);
  if (n <= 0) return energy;
  std::vector<cv::Mat> channels;
  cv::split(image, channels);
  const cv::Rect valid(cv::Point(0, 0), placements);
  for (cv::Mat c : channels) {
    c.convertTo(c, CV_64F);
    cv::Mat s1, s2;
    cv::filter2D(c, s1, CV_64F, kernel, cv::Point(0, 0), 0, cv::BORDER_CONSTANT);
    cv::filter2D(c.mul(c), s2, CV_64F, kernel, cv::Point(0, 0), 0, cv::BORDER_CONSTANT);
    energy += s2(valid) - s1(valid).mul(s1(valid)) / n;
  }
  return energy;
}

/// A match needs scene detail: below this fraction of the template's own energy a placement
/// covers (nearly) uniform surface, where OpenCV's masked TM_CCOEFF_NORMED divides by almost
/// zero and returns arbitrary values up to 1 (it matched bare table before this guard).
constexpr double kMinEnergyFraction = 0.05;

/// Keeps, per cell, the best score of any template pose that puts the grasp point there.
struct Accumulator {
  cv::Mat score, angle, width;
  explicit Accumulator(cv::Size size)
      : score(cv::Mat::zeros(size, CV_32FC1)), angle(score.clone()), width(score.clone()) {}

  /// Shifts `response` so that entry (x, y) lands on (x + dx, y + dy) and keeps the maxima.
  void add(const cv::Mat& response, int dx, int dy, double angle_deg, double width_px) {
    const cv::Rect src_all(0, 0, response.cols, response.rows);
    const cv::Rect dst_all(0, 0, score.cols, score.rows);
    const cv::Rect dst = (src_all + cv::Point(dx, dy)) & dst_all;
    if (dst.empty()) return;
    const cv::Mat src = response(dst - cv::Point(dx, dy));
    cv::Mat better = src > score(dst);
    src.copyTo(score(dst), better);
    angle(dst).setTo(angle_deg, better);
    width(dst).setTo(width_px, better);
  }
};

}  // namespace

GraspMaps TemplateMatchPolicy::predict(const RgbdImage& image) {
  const cv::Mat scene = matchingImage(image, o_.scale, o_.height_weight);
  GraspMaps maps;
  maps.encoding = MapEncoding::QualityAngleWidth;
  maps.width_scale_px = o_.width_scale_px;
  maps.image_size = cv::Size(image.width(), image.height());
  for (int b = 0; b < branches_; ++b) {
    Accumulator acc(scene.size());
    if (b < int(templates_.size()))
      for (const Template& t : templates_[b]) {
        const int side = int(std::ceil(std::hypot(t.image.cols, t.image.rows))) | 1;  // odd: a centre pixel
        if (side >= scene.cols || side >= scene.rows) continue;
        for (int r = 0; r < o_.rotations; ++r) {
          const double deg = 360.0 * r / o_.rotations;
          // Rotate counter-clockwise as seen (OpenCV's positive angle) about the crop centre,
          // into a square canvas whose centre is that crop centre.
          cv::Mat M = cv::getRotationMatrix2D(cv::Point2f((t.image.cols - 1) / 2.f, (t.image.rows - 1) / 2.f), deg, 1.0);
          M.at<double>(0, 2) += (side - t.image.cols) / 2.0;
          M.at<double>(1, 2) += (side - t.image.rows) / 2.0;
          cv::Mat rt, rm;
          cv::warpAffine(t.image, rt, M, cv::Size(side, side), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
          cv::warpAffine(t.mask, rm, M, cv::Size(side, side), cv::INTER_NEAREST, cv::BORDER_CONSTANT);
          if (cv::countNonZero(rm) < 4) continue;
          cv::Mat response;
          cv::matchTemplate(scene, rt, response, cv::TM_CCOEFF_NORMED, rm);
          cv::patchNaNs(response, 0.0);
          cv::Scalar mean, stddev;
          cv::meanStdDev(rt, mean, stddev, rm);
          const double own = double(cv::countNonZero(rm)) *
                             (stddev[0] * stddev[0] + stddev[1] * stddev[1] + stddev[2] * stddev[2] + stddev[3] * stddev[3]);
          response.setTo(0.0, maskedEnergy(scene, rm, response.size()) < kMinEnergyFraction * own);
          cv::max(response, 0.0, response);
          cv::min(response, 1.0, response);
          // The grasp offset turns with the template (counter-clockwise as seen, v down).
          const double a = deg * M_PI / 180.0;
          const double ox = t.grasp_offset.x * std::cos(a) + t.grasp_offset.y * std::sin(a);
          const double oy = -t.grasp_offset.x * std::sin(a) + t.grasp_offset.y * std::cos(a);
          const int dx = int(std::lround((side - 1) / 2.0 + ox)), dy = int(std::lround((side - 1) / 2.0 + oy));
          acc.add(response, dx, dy, wrapGraspAngleDeg(t.angle_deg + deg), t.width_px);
        }
      }
    cv::Mat cos2(acc.score.size(), CV_32FC1), sin2(acc.score.size(), CV_32FC1);
    for (int y = 0; y < acc.score.rows; ++y)
      for (int x = 0; x < acc.score.cols; ++x) {
        const double th = 2.0 * acc.angle.at<float>(y, x) * M_PI / 180.0;
        cos2.at<float>(y, x) = float(std::cos(th));
        sin2.at<float>(y, x) = float(std::sin(th));
      }
    maps.branches.push_back({acc.score, cos2, sin2, acc.width / o_.width_scale_px});
  }
  return maps;
}

}  // namespace fewgrasp::template_match
