#include "fewgrasp/serve/map_views.h"

#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/error.h"
#include "fewgrasp/evaluation/compare_figure.h"

namespace fewgrasp::serve {
namespace {

const std::vector<cv::Mat>& channels(const GraspMaps& maps, int branch) {
  if (branch < 0 || branch >= int(maps.branches.size()))
    throw UsageError("map views: branch " + std::to_string(branch) + " absent; the maps have " +
                     std::to_string(maps.branches.size()));
  return maps.branches[branch];
}

// Index of the largest of channels [first, first + count) per cell.
cv::Mat argmaxOver(const std::vector<cv::Mat>& ch, int first, int count) {
  cv::Mat best = ch[first].clone(), index(best.size(), CV_32FC1, cv::Scalar(0));
  for (int c = 1; c < count; ++c) {
    const cv::Mat greater = ch[first + c] > best;
    ch[first + c].copyTo(best, greater);
    index.setTo(float(c), greater);
  }
  return index;
}

cv::Mat upsample(const cv::Mat& m, cv::Size size, int interpolation) {
  cv::Mat out;
  cv::resize(m, out, size, 0, 0, interpolation);
  return out;
}

cv::Mat greyOf(const cv::Mat& rgb) {
  cv::Mat g, out;
  cv::cvtColor(rgb, g, cv::COLOR_RGB2GRAY);
  cv::cvtColor(g, out, cv::COLOR_GRAY2RGB);
  return out;
}

// Colour `bgr` (8UC3, BGR) weighted by confidence over a darkened grey query (RGB out).
cv::Mat overGrey(const cv::Mat& bgr, const cv::Mat& confidence, const cv::Mat& query_rgb) {
  cv::Mat colour, weight3, base, out;
  cv::cvtColor(bgr, colour, cv::COLOR_BGR2RGB);
  cv::Mat w;
  cv::merge(std::vector<cv::Mat>(3, confidence), w);
  colour.convertTo(colour, CV_32FC3);
  greyOf(query_rgb).convertTo(base, CV_32FC3, 0.5);
  out = base.mul(cv::Scalar::all(1.0) - w) + colour.mul(w);
  out.convertTo(out, CV_8UC3);
  return out;
}

}  // namespace

cv::Mat mapAngleDeg(const GraspMaps& maps, int branch) {
  const auto& ch = channels(maps, branch);
  if (maps.encoding == MapEncoding::GraspPrimitives)
    return argmaxOver(ch, 0, maps.layout.orientations) * (180.0 / maps.layout.orientations);
  cv::Mat angle(ch[1].size(), CV_32FC1);
  for (int r = 0; r < angle.rows; ++r)
    for (int c = 0; c < angle.cols; ++c) {
      double a = 0.5 * std::atan2(ch[2].at<float>(r, c), ch[1].at<float>(r, c)) * 180.0 / M_PI;
      angle.at<float>(r, c) = float(wrapGraspAngleDeg(a));
    }
  return angle;
}

cv::Mat mapWidthPx(const GraspMaps& maps, int branch) {
  const auto& ch = channels(maps, branch);
  if (maps.encoding == MapEncoding::GraspPrimitives)
    return (argmaxOver(ch, maps.layout.orientations, maps.layout.widths) + 1.0) * (maps.layout.max_width_px / maps.layout.widths);
  return ch[3] * maps.width_scale_px;
}

BranchViews branchViews(const GraspMaps& maps, int branch, const RgbdImage& query) {
  (void)channels(maps, branch);
  const cv::Size size = query.rgb.size();
  cv::Mat conf = upsample(evaluation::displayConfidence(maps, branch), size, cv::INTER_LINEAR);
  cv::min(cv::max(conf, 0.0), 1.0, conf);
  BranchViews v;
  {
    cv::Mat c8, heat;
    conf.convertTo(c8, CV_8UC1, 255.0);
    cv::applyColorMap(c8, heat, cv::COLORMAP_JET);
    cv::Mat alpha = conf * 0.6 + 0.2;
    v.heat = overGrey(heat, alpha, query.rgb);
  }
  {
    // OpenCV's 8-bit hue runs over 0..180, as a grasp angle does.
    cv::Mat hue = upsample(mapAngleDeg(maps, branch), size, cv::INTER_NEAREST), h8, hsv, bgr;
    hue.convertTo(h8, CV_8UC1);
    cv::merge(std::vector<cv::Mat>{h8, cv::Mat(size, CV_8UC1, cv::Scalar(255)), cv::Mat(size, CV_8UC1, cv::Scalar(255))}, hsv);
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    v.orientation = overGrey(bgr, conf, query.rgb);
  }
  {
    const double widest = maps.encoding == MapEncoding::GraspPrimitives ? maps.layout.max_width_px : maps.width_scale_px;
    cv::Mat w = upsample(mapWidthPx(maps, branch), size, cv::INTER_NEAREST) / widest, w8, bgr;
    cv::min(cv::max(w, 0.0), 1.0, w);
    w.convertTo(w8, CV_8UC1, 255.0);
    cv::applyColorMap(w8, bgr, cv::COLORMAP_VIRIDIS);
    v.width = overGrey(bgr, conf, query.rgb);
  }
  return v;
}

cv::Mat graspsOverlay(const RgbdImage& query, const std::vector<DecodedGrasp>& grasps) {
  cv::Mat out = query.rgb.clone();
  for (const auto& g : grasps) {
    const cv::Scalar colour = g.branch == 0 ? cv::Scalar(230, 40, 40) : cv::Scalar(40, 90, 240);
    evaluation::drawGrasp(out, g.pixel, colour, 1.0, 2);
    char text[48];
    std::snprintf(text, sizeof text, "o%d %.2f", g.branch + 1, g.pixel.score);
    cv::putText(out, text, cv::Point(int(g.pixel.x) + 6, int(g.pixel.y) - 6), cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv::LINE_AA);
    if (g.second_point_px) cv::circle(out, cv::Point(int(g.second_point_px->x()), int(g.second_point_px->y())), 4, colour, 2);
  }
  return out;
}

std::string encodePng(const cv::Mat& rgb) {
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<uchar> buf;
  if (!cv::imencode(".png", bgr, buf)) throw Exception("cannot encode a PNG");
  return std::string(buf.begin(), buf.end());
}

}  // namespace fewgrasp::serve
