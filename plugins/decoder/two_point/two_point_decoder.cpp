#include "two_point_decoder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "fewgrasp/core/error.h"
#include "fewgrasp/execution/held_footprint.h"
#include "robot_frame.h"

namespace fewgrasp::two_point {

plugin::ParamSchema TwoPointDecoder::schema() {
  plugin::ParamSchema s;
  s.number("threshold", 0.0, "smallest confidence of p1 and of p2 for a grasp (paper: 0.8 to pick or skip)")
      .range(0.0, 1.0);
  s.flag("refine", true, "refine each peak to sub-cell precision (three-point log-parabola fit along u and v)");
  s.flag("refine_angle", true,
         "refine the closing angle between orientation bins (three-point fit over the neighbouring bins at p1); "
         "false: the bin's angle, as in the paper");
  s.text("closing", std::string("maps"),
         "gripper closing direction: the best orientation primitive at p1 (maps), or across / along p1->p2")
      .oneOf({"maps", "perpendicular", "parallel"});
  s.integer("point_branch", 0, "branch giving the grasping point p1").range(0, 15);
  s.integer("second_branch", 1, "branch giving the second point p2").range(0, 15);
  s.number("second_point_within_m", 0.0,
           "look for p2 only this far from p1 (m; both lie on one object, e.g. 0.07 for a peg's tip); "
           "0 = anywhere in the image (the paper)")
      .range(0.0, 2.0);
  s.flag("second_point_on_object", false,
         "look for p2 only on the raised surface that p1 lies on in the depth image (objects touching p1's "
         "count as one); false: depth is not used");
  return s;
}

TwoPointDecoder::TwoPointDecoder(const plugin::Params& p) {
  o_.threshold = p.get<double>("threshold");
  o_.refine = p.get<bool>("refine");
  o_.refine_angle = p.get<bool>("refine_angle");
  const std::string c = p.get<std::string>("closing");
  o_.closing = c == "perpendicular" ? ClosingSource::Perpendicular
               : c == "parallel"    ? ClosingSource::Parallel
                                    : ClosingSource::Maps;
  o_.point_branch = p.get<int>("point_branch");
  o_.second_branch = p.get<int>("second_branch");
  o_.second_point_within_m = p.get<double>("second_point_within_m");
  o_.second_point_on_object = p.get<bool>("second_point_on_object");
  if (o_.point_branch == o_.second_branch) {
    std::ostringstream s;
    s << "two_point decoder: point_branch = second_branch = " << o_.point_branch
      << "; expected two different branches";
    throw InputError(s.str());
  }
}

cv::Mat confidenceMap(const GraspMaps& maps, int branch) {
  const auto& ch = maps.branches.at(branch);
  const int n = maps.layout.orientations, m = maps.layout.widths;
  cv::Mat orient = ch[0].clone(), width = ch[n].clone();
  for (int i = 1; i < n; ++i) cv::max(orient, ch[i], orient);
  for (int j = 1; j < m; ++j) cv::max(width, ch[n + j], width);
  return 0.5 * (orient + width);
}

double parabolicPeakOffset(double l, double c, double r) {
  if (l > 0 && c > 0 && r > 0) {
    l = std::log(l);
    c = std::log(c);
    r = std::log(r);
  }
  const double d = l - 2 * c + r;
  return d < 0 ? std::clamp(0.5 * (l - r) / d, -0.5, 0.5) : 0.0;
}

Peak findPeak(const cv::Mat& conf, bool refine) {
  Peak p;
  double best = 0;
  cv::minMaxLoc(conf, nullptr, &best, nullptr, &p.cell);
  p.confidence = best;
  p.refined = cv::Point2d(p.cell);
  if (!refine) return p;
  // Three-point fit along each axis through the peak and its two neighbours: a parabola on
  // the logarithm (exact for a Gaussian blob) when all three are positive, else on the values.
  const int x = p.cell.x, y = p.cell.y;
  if (x > 0 && x + 1 < conf.cols)
    p.refined.x += parabolicPeakOffset(conf.at<float>(y, x - 1), conf.at<float>(y, x), conf.at<float>(y, x + 1));
  if (y > 0 && y + 1 < conf.rows)
    p.refined.y += parabolicPeakOffset(conf.at<float>(y - 1, x), conf.at<float>(y, x), conf.at<float>(y + 1, x));
  return p;
}

double objectAngleDeg(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2) {
  double a = std::atan2(-(p2.y() - p1.y()), p2.x() - p1.x()) * 180.0 / M_PI;  // -v is "up"
  if (a < 0) a += 360.0;
  return a >= 360.0 ? 0.0 : a;
}

namespace {
int argmaxAt(const GraspMaps& maps, int branch, int first, int count, cv::Point cell) {
  int best = 0;
  for (int i = 1; i < count; ++i)
    if (maps.branches[branch][first + i].at<float>(cell) > maps.branches[branch][first + best].at<float>(cell))
      best = i;
  return best;
}
}  // namespace

std::vector<DecodedGrasp> TwoPointDecoder::decode(const GraspMaps& maps, const RgbdImage& image) const {
  if (maps.encoding != MapEncoding::GraspPrimitives)
    throw UsageError("two_point decoder: maps are QualityAngleWidth; expected GraspPrimitives (IGML maps)");
  maps.validate();
  const int needed = std::max(o_.point_branch, o_.second_branch) + 1;
  if (int(maps.branches.size()) < needed) {
    std::ostringstream s;
    s << "two_point decoder: maps have " << maps.branches.size() << " branch(es); p1 from branch "
      << o_.point_branch << " and p2 from branch " << o_.second_branch << " need " << needed;
    throw UsageError(s.str());
  }
  const double cw = maps.cellWidthPx(), ch = maps.cellHeightPx();
  const auto toPixel = [&](cv::Point2d c) { return Eigen::Vector2d((c.x + 0.5) * cw - 0.5, (c.y + 0.5) * ch - 0.5); };
  const Peak a = findPeak(confidenceMap(maps, o_.point_branch), o_.refine);
  const Eigen::Vector2d p1 = toPixel(a.refined);
  cv::Mat second_conf = confidenceMap(maps, o_.second_branch);
  // Where p2 may be: within second_point_within_m of p1, on p1's raised surface, or anywhere.
  double radius_px = std::numeric_limits<double>::infinity();
  if (o_.second_point_within_m > 0) {
    const double depth = quality_peaks::depthUnder(image, p1.x(), p1.y());
    if (!(depth > 0))
      throw UsageError("two_point decoder: second_point_within_m needs a depth image to turn metres into pixels");
    radius_px = image.camera.metresToPixels(o_.second_point_within_m, depth);
  }
  std::optional<execution::RaisedSurface> on;
  if (o_.second_point_on_object) {
    if (image.depth.empty())
      throw UsageError("two_point decoder: second_point_on_object needs a depth image to find p1's object");
    // Every raised pixel connected to p1, whatever the height steps between (a bottle's neck
    // is far lower than its body): objects touching p1's count as one.
    execution::FootprintOptions surface;
    surface.min_height_m = 0.008;
    surface.max_step_m = 10.0;
    surface.seed_search_px = 3.0;
    on = execution::raisedSurfaceAt(image, p1, cv::Rect(0, 0, image.width(), image.height()), surface);
    if (!on) return {};  // p1 on bare table: there is no object to grasp or to find p2 on
  }
  for (int y = 0; y < second_conf.rows; ++y)
    for (int x = 0; x < second_conf.cols; ++x) {
      bool allowed = (toPixel(cv::Point2d(x, y)) - p1).norm() <= radius_px;
      if (allowed && on) {
        // A cell counts when any of its pixels lies on p1's object (a tip may end mid-cell).
        const cv::Rect cell(int(std::floor(x * cw)), int(std::floor(y * ch)), int(std::ceil(cw)), int(std::ceil(ch)));
        allowed = cv::countNonZero(on->mask(cell & cv::Rect(0, 0, on->mask.cols, on->mask.rows))) > 0;
      }
      if (!allowed) second_conf.at<float>(y, x) = -1.0f;  // below every sigmoid confidence
    }
  const Peak b = findPeak(second_conf, o_.refine);
  if (a.confidence < o_.threshold || b.confidence < o_.threshold) return {};
  const Eigen::Vector2d p2 = toPixel(b.refined);
  const double object_angle = objectAngleDeg(p1, p2);

  const auto grasp = [&](int branch, const Peak& peak, const Eigen::Vector2d& px) {
    const int n = maps.layout.orientations, m = maps.layout.widths;
    DecodedGrasp g;
    g.branch = branch;
    g.pixel.x = px.x();
    g.pixel.y = px.y();
    const int bin = argmaxAt(maps, branch, 0, n, peak.cell);
    g.pixel.angle_deg = maps.layout.orientationDeg(bin);
    if (o_.refine_angle && n >= 3) {
      // Orientation bins wrap round: the neighbour of bin 0 is bin n - 1 (180 degrees on).
      const auto score = [&](int i) { return double(maps.branches[branch][(i + n) % n].at<float>(peak.cell)); };
      const double offset = parabolicPeakOffset(score(bin - 1), score(bin), score(bin + 1));
      g.pixel.angle_deg = wrapGraspAngleDeg(maps.layout.orientationDeg(bin) + offset * 180.0 / n);
    }
    g.pixel.width_px = maps.layout.widthPx(argmaxAt(maps, branch, n, m, peak.cell));
    g.pixel.score = std::clamp(peak.confidence, 0.0, 1.0);
    g.object_angle_deg = object_angle;
    return g;
  };
  DecodedGrasp first = grasp(o_.point_branch, a, p1);
  if (o_.closing == ClosingSource::Perpendicular) first.pixel.angle_deg = wrapGraspAngleDeg(object_angle + 90.0);
  if (o_.closing == ClosingSource::Parallel) first.pixel.angle_deg = wrapGraspAngleDeg(object_angle);
  first.second_point_px = p2;
  first.robot = quality_peaks::toRobotFrame(first.pixel, image);
  DecodedGrasp second = grasp(o_.second_branch, b, p2);
  second.robot = quality_peaks::toRobotFrame(second.pixel, image);
  return {first, second};
}

}  // namespace fewgrasp::two_point
