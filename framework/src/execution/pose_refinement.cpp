#include "fewgrasp/execution/pose_refinement.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/error.h"
#include "fewgrasp/execution/grasp_command.h"
#include "fewgrasp/execution/held_footprint.h"

namespace fewgrasp::execution {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

// Depth near a pixel: the median of the valid readings in a 5x5 window, else the nearest
// reading within `search_px`; 0 if none.
double depthNear(const RgbdImage& view, double u, double v, int search_px = 8) {
  const int cu = int(std::lround(u)), cv_ = int(std::lround(v));
  for (int r = 2; r <= std::max(2, search_px); r += 2) {
    std::vector<float> vals;
    for (int y = cv_ - r; y <= cv_ + r; ++y)
      for (int x = cu - r; x <= cu + r; ++x)
        if (x >= 0 && y >= 0 && x < view.depth.cols && y < view.depth.rows && view.depth.at<float>(y, x) > 0)
          vals.push_back(view.depth.at<float>(y, x));
    if (!vals.empty()) {
      std::nth_element(vals.begin(), vals.begin() + vals.size() / 2, vals.end());
      return vals[vals.size() / 2];
    }
  }
  return 0;
}

// The robot-frame point on the top surface above table point xy, and its pixel: the pixel of
// (xy, z) is where the surface is read, twice, starting from height z_guess.
std::pair<Eigen::Vector3d, Eigen::Vector2d> onSurface(const RgbdImage& view, const Eigen::Vector2d& xy, double z_guess) {
  Eigen::Vector3d p(xy.x(), xy.y(), z_guess);
  Eigen::Vector2d px = view.camera.robotToPixel(p);
  for (int pass = 0; pass < 2; ++pass) {
    if (const auto z = surfaceHeight(view, px.x(), px.y(), 4.0)) p.z() = *z;
    px = view.camera.robotToPixel(p);
  }
  return {p, px};
}

// Image angle in [0, 360) of the direction from robot-frame point a to b as seen.
double imageAngleDeg(const RgbdImage& view, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector2d pa = view.camera.robotToPixel(a), pb = view.camera.robotToPixel(b);
  double deg = std::atan2(-(pb.y() - pa.y()), pb.x() - pa.x()) * kRadToDeg;  // -v is "up", as the decoder
  if (deg < 0) deg += 360.0;
  return deg >= 360.0 ? 0.0 : deg;
}

double angleBetweenDeg(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double n = a.norm() * b.norm();
  if (!(n > 0)) return 180.0;
  return std::acos(std::clamp(a.dot(b) / n, -1.0, 1.0)) * kRadToDeg;
}

struct Section {
  double s_min = 1e9, s_max = -1e9;
  int count = 0;
};

// Cross-sections of the points along axis e1 through c, `bin` long; index 0 starts at t_lo.
std::vector<Section> sections(const std::vector<Eigen::Vector2d>& pts, const Eigen::Vector2d& c,
                              const Eigen::Vector2d& e1, double bin, double& t_lo) {
  const Eigen::Vector2d e2 = perp(e1);
  t_lo = 1e9;
  double t_hi = -1e9;
  for (const auto& p : pts) {
    const double t = (p - c).dot(e1);
    t_lo = std::min(t_lo, t);
    t_hi = std::max(t_hi, t);
  }
  std::vector<Section> out(std::size_t(std::floor((t_hi - t_lo) / bin)) + 1);
  for (const auto& p : pts) {
    const double t = (p - c).dot(e1), s = (p - c).dot(e2);
    Section& sec = out[std::min(out.size() - 1, std::size_t((t - t_lo) / bin))];
    sec.s_min = std::min(sec.s_min, s);
    sec.s_max = std::max(sec.s_max, s);
    ++sec.count;
  }
  return out;
}

struct SlopeAxis {
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();
  double anisotropy = 0;  // 1 - smallest / largest eigenvalue of the gradients' second moment
};

// The direction in which the surface does not slope: the eigenvector of the smallest
// eigenvalue of sum(grad z grad z^T), each gradient that of a plane fitted to the points of a
// 9 x 9 window wholly on the surface (a rendered or measured surface is terraced: differences
// of neighbouring pixels would point along the pixel grid). Slopes over 2 (63 degrees: an edge,
// a step) are left out; a surface that barely slopes anywhere (flat tops) has no such axis
// (anisotropy 0).
SlopeAxis slopeAxis(const RaisedSurface& s) {
  SlopeAxis out;
  constexpr int kHalf = 4;
  const int W = s.roi.width, H = s.roi.height;
  cv::Mat inside;  // 1 where the whole window is on the surface
  cv::erode(s.mask, inside, cv::getStructuringElement(cv::MORPH_RECT, {2 * kHalf + 1, 2 * kHalf + 1}));
  Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
  int n = 0;
  for (int y = kHalf; y < H - kHalf; y += 2)
    for (int x = kHalf; x < W - kHalf; x += 2) {
      if (!inside.at<uchar>(y, x)) continue;
      // z = z0 + g . (p - p_centre), least squares over the window.
      const Eigen::Vector3d c = s.points[std::size_t(y * W + x)];
      Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
      Eigen::Vector3d b = Eigen::Vector3d::Zero();
      for (int dy = -kHalf; dy <= kHalf; ++dy)
        for (int dx = -kHalf; dx <= kHalf; ++dx) {
          const Eigen::Vector3d q = s.points[std::size_t((y + dy) * W + x + dx)] - c;
          const Eigen::Vector3d row(q.x(), q.y(), 1.0);
          A += row * row.transpose();
          b += row * q.z();
        }
      const Eigen::Vector3d plane = A.ldlt().solve(b);
      const Eigen::Vector2d g = plane.head<2>();
      if (!g.allFinite() || g.norm() > 2.0) continue;
      J += g * g.transpose();
      ++n;
    }
  if (n < 20 || J.trace() / n < 0.01) return out;  // mean slope under 0.1: nothing to go by
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(J);
  out.anisotropy = 1.0 - eig.eigenvalues()(0) / std::max(eig.eigenvalues()(1), 1e-12);
  out.axis = eig.eigenvectors().col(0).normalized();
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

std::string toString(PoseRefusal r) {
  switch (r) {
    case PoseRefusal::None: return "none";
    case PoseRefusal::NoObject: return "no_object";
    case PoseRefusal::AxisAmbiguous: return "axis_ambiguous";
    case PoseRefusal::AxisDisagrees: return "axis_disagrees";
    case PoseRefusal::HeadNotFound: return "head_not_found";
  }
  return "?";
}

double RefinedPose::widthAt(double t) const {
  std::vector<double> near;
  for (std::size_t i = 0; i < section_t.size(); ++i)
    if (std::abs(section_t[i] - t) <= 0.003) near.push_back(section_width[i]);
  return median(near);
}

PoseRefinement refinePose(const RgbdImage& view, const DecodedGrasp& g, const PoseRefinementOptions& o) {
  if (!g.second_point_px) throw UsageError("refinePose: the decoded grasp has no second point p2 (use a two-point decoder)");
  PoseRefinement out;
  const Eigen::Vector2d p1_px(g.pixel.x, g.pixel.y);
  const DecodedPose dec = decodedPose(g, view);
  double d1 = depthNear(view, p1_px.x(), p1_px.y());
  if (!(d1 > 0)) d1 = view.camera.depthOf(g.robot.position);
  const int r = std::max(1, int(std::ceil(view.camera.metresToPixels(o.max_radius_m, d1))));
  FootprintOptions fill;
  fill.min_height_m = o.min_height_m;
  fill.max_step_m = o.max_step_m;
  fill.seed_search_px = o.seed_search_px;
  const int cu = int(std::lround(p1_px.x())), cv_ = int(std::lround(p1_px.y()));
  const auto surface = raisedSurfaceAt(view, p1_px, cv::Rect(cu - r, cv_ - r, 2 * r + 1, 2 * r + 1), fill);
  if (!surface) {
    out.reason = "no raised surface near p1 in the depth image";
    return out;
  }
  std::vector<Eigen::Vector2d> pts;
  std::vector<double> heights;     // of each point, for the head's rim band ...
  std::vector<cv::Vec3f> colours;  // ... and the colour of its pixel
  for (int y = 0; y < surface->roi.height; ++y)
    for (int x = 0; x < surface->roi.width; ++x)
      if (surface->mask.at<uchar>(y, x)) {
        const Eigen::Vector3d& p3 = surface->points[std::size_t(y * surface->roi.width + x)];
        const Eigen::Vector2d p = p3.head<2>();
        if ((p - dec.p1).norm() > o.max_radius_m) continue;
        pts.push_back(p);
        heights.push_back(p3.z());
        const cv::Point px(surface->roi.x + x, surface->roi.y + y);
        colours.push_back(view.rgb.empty() ? cv::Vec3f() : cv::Vec3f(view.rgb.at<cv::Vec3b>(px)));
      }
  if (pts.size() < 30) {
    out.reason = fmt::format("only {} pixels of object near p1 in the depth image", pts.size());
    return out;
  }

  // Principal axis of the outline.
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& p : pts) c += p;
  c /= double(pts.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : pts) cov += (p - c) * (p - c).transpose();
  cov /= double(pts.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  Eigen::Vector2d e1 = eig.eigenvectors().col(1).normalized();
  RefinedPose pose;
  pose.pixels = pts.size();
  pose.elongation = std::sqrt(std::max(eig.eigenvalues()(1), 0.0) / std::max(eig.eigenvalues()(0), 1e-12));
  // A short object's outline may be nearly square (a mug with its handle); lying on its side,
  // its round body still slopes only across the axis. The direction without slope, from the
  // surface gradients (steps and edges left out), gives the axis then.
  const SlopeAxis slope = slopeAxis(*surface);
  pose.slope_anisotropy = slope.anisotropy;
  const bool by_outline = pose.elongation >= o.min_elongation;
  const bool by_slope = !by_outline && slope.anisotropy >= o.min_slope_anisotropy;
  if (by_slope) e1 = slope.axis;
  pose.axis_from_slope = by_slope;

  // Straighten to the midline of the cross-sections: a line through their middles, fitted
  // without the sections much wider than usual (a handle beside the body).
  const double pixel_m = view.camera.pixelsToMetres(1.0, d1);
  double t_lo = 0;
  std::vector<Section> secs;
  for (int pass = 0; pass < 3; ++pass) {
    secs = sections(pts, c, e1, o.bin_m, t_lo);
    std::vector<double> widths;
    for (const auto& s : secs)
      if (s.count >= 2) widths.push_back(s.s_max - s.s_min);
    const double wide = o.wide_section_factor * median(widths);
    double n = 0, st = 0, ss = 0, stt = 0, sts = 0;
    for (std::size_t i = 0; i < secs.size(); ++i) {
      const Section& s = secs[i];
      if (s.count < 2 || s.s_max - s.s_min > wide) continue;
      const double t = t_lo + (double(i) + 0.5) * o.bin_m, m = 0.5 * (s.s_min + s.s_max);
      n += 1;
      st += t;
      ss += m;
      stt += t * t;
      sts += t * m;
    }
    if (n < 3) break;
    const double den = n * stt - st * st;
    // An axis from the slope is kept (the sections of a short mug are few and its handle's
    // edge uneven); only the midline's offset is fitted then.
    const double b = by_slope || !(den > 1e-12) ? 0.0 : (n * sts - st * ss) / den;
    const double a = by_slope ? ss / n : (ss - b * st) / n;
    c += a * perp(e1);
    e1 = (e1 + b * perp(e1)).normalized();
  }
  secs = sections(pts, c, e1, o.bin_m, t_lo);
  double first = 1e9, last = -1e9;
  for (std::size_t i = 0; i < secs.size(); ++i)
    if (secs[i].count >= 2) {
      first = std::min(first, t_lo + double(i) * o.bin_m);
      last = std::max(last, t_lo + double(i + 1) * o.bin_m);
    }
  if (first > last) { first = t_lo; last = t_lo + o.bin_m; }
  const Eigen::Vector2d e_fit = e1;  // the sections' axis
  // The head is on p2's side, as the decoder says.
  if ((dec.p2 - dec.p1).dot(e1) < 0) {
    e1 = -e1;
    std::swap(first, last);
    first = -first;
    last = -last;
  }
  pose.axis = e1;
  pose.head_yaw_rad = std::atan2(e1.y(), e1.x());
  pose.centre = c + 0.5 * (first + last) * e1;
  pose.half_length_m = 0.5 * (last - first);
  for (std::size_t i = 0; i < secs.size(); ++i) {
    if (secs[i].count < 2) continue;
    const Eigen::Vector2d at = c + (t_lo + (double(i) + 0.5) * o.bin_m) * e_fit;
    pose.section_t.push_back((at - pose.centre).dot(pose.axis));
    pose.section_width.push_back(secs[i].s_max - secs[i].s_min + pixel_m);
  }
  pose.axis_change_deg = angleBetweenDeg(dec.p2 - dec.p1, pose.axis);

  // Which end is the head by what the camera sees; where its cue is clear and puts the head
  // at the other end, the axis turns round and p2 is mirrored there (as far from the middle).
  if (o.head_end.by_width || o.head_end.by_band) {
    std::vector<OutlineSample> samples(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i)
      samples[i] = {(pts[i] - pose.centre).dot(pose.axis), (pts[i] - pose.centre).dot(perp(pose.axis)), heights[i],
                    colours[i]};
    pose.head_end = headEndSeen(pose.section_t, pose.section_width, samples, pose.half_length_m, o.head_end);
    if (pose.head_end.side < 0) {
      pose.head_turned = true;
      pose.axis = -pose.axis;
      pose.head_yaw_rad = std::atan2(pose.axis.y(), pose.axis.x());
      for (double& t : pose.section_t) t = -t;
    }
  }
  // Along the axis towards the head; mirrored when the head was turned round.
  const double t2_decoded = (dec.p2 - pose.centre).dot(pose.axis) * (pose.head_turned ? -1.0 : 1.0);

  const double t1 = std::clamp((dec.p1 - pose.centre).dot(pose.axis), -pose.half_length_m, pose.half_length_m);
  const double t2_raw = t2_decoded;
  const double t2 = std::clamp(t2_raw, -pose.half_length_m, pose.half_length_m);
  std::tie(pose.p1, pose.p1_px) = onSurface(view, pose.centre + t1 * pose.axis, g.robot.position.z());
  std::tie(pose.p2, pose.p2_px) = onSurface(view, pose.centre + t2 * pose.axis, g.robot.position.z());
  pose.object_angle_deg = imageAngleDeg(view, pose.p1, pose.p2);
  double off_object = 1e9;
  for (const auto& p : pts) off_object = std::min(off_object, (p - dec.p2).norm());
  out.pose = pose;

  if (!by_outline && !by_slope) {
    out.refusal = PoseRefusal::AxisAmbiguous;
    out.reason = fmt::format("the outline in depth has no clear long axis (extents {:.2f} : 1, at least {:.2f} needed) "
                             "and its surface slopes every way (anisotropy {:.2f}, at least {:.2f} needed)",
                             pose.elongation, o.min_elongation, slope.anisotropy, o.min_slope_anisotropy);
  } else if (const double most = pose.head_end.side != 0 ? o.max_axis_disagreement_with_cue_deg
                                                           : o.max_axis_disagreement_deg;
             pose.axis_change_deg > most) {
    out.refusal = PoseRefusal::AxisDisagrees;
    out.reason = fmt::format("p1 -> p2 is {:.0f} degrees from the outline's axis in depth (at most {:.0f}{})",
                             pose.axis_change_deg, most, pose.head_end.side != 0 ? " with the head's end seen" : "");
  } else if (off_object > o.max_head_off_object_m) {
    out.refusal = PoseRefusal::HeadNotFound;
    out.reason = fmt::format("p2 lies {:.1f} mm off the object's outline in depth (at most {:.1f})",
                             off_object * 1000, o.max_head_off_object_m * 1000);
  } else if (t2_raw < o.min_head_fraction * pose.half_length_m) {
    out.refusal = PoseRefusal::HeadNotFound;
    out.reason = fmt::format("p2 is {:.0f} mm from the middle of a {:.0f} mm object: no end of it is the head",
                             t2_raw * 1000, 2000 * pose.half_length_m);
  } else {
    out.refusal = PoseRefusal::None;
    out.reason = fmt::format("axis moved {:.1f} degrees, p1 {:.1f} mm, p2 {:.1f} mm by the depth{}",
                             pose.axis_change_deg, (pose.p1.head<2>() - dec.p1).norm() * 1000,
                             (pose.p2.head<2>() - dec.p2).norm() * 1000,
                             pose.head_turned ? "; head turned to the other end: " + pose.head_end.reason : "");
  }
  return out;
}

DecodedGrasp refinedGrasp(const DecodedGrasp& decoded, const RefinedPose& pose, const RgbdImage& view, double along_m) {
  DecodedGrasp g = decoded;
  const auto [p, px] = onSurface(view, pose.p1.head<2>() + along_m * pose.axis, pose.p1.z());
  g.pixel.x = px.x();
  g.pixel.y = px.y();
  double yaw = pose.head_yaw_rad + M_PI / 2;  // across the axis
  if (yaw > M_PI) yaw -= 2 * M_PI;
  const Eigen::Vector3d closing(std::cos(yaw), std::sin(yaw), 0.0);
  g.pixel.angle_deg = wrapGraspAngleDeg(imageAngleDeg(view, p, p + 0.01 * closing));
  g.robot.position = p;
  g.robot.yaw_rad = yaw;
  g.robot.width_m = std::max(decoded.robot.width_m, pose.widthAt(pose.p1T() + along_m));
  const double d = view.camera.depthOf(p);
  g.pixel.width_px = view.camera.metresToPixels(g.robot.width_m, d);
  g.second_point_px = pose.p2_px;
  g.object_angle_deg = pose.object_angle_deg;
  return g;
}

PoseError poseError(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, double head_yaw_rad,
                    const world::PlacedObject& truth) {
  for (const auto& pt : truth.model->points) {
    if (!pt.second_point) continue;
    const Eigen::Vector2d t1 = truth.pose.toRobot(pt.position).head<2>(), t2 = truth.pose.toRobot(*pt.second_point).head<2>();
    PoseError e;
    e.p1_mm = (p1 - t1).norm() * 1000;
    e.p2_mm = (p2 - t2).norm() * 1000;
    e.axis_deg = angleBetweenDeg(t2 - t1, Eigen::Vector2d(std::cos(head_yaw_rad), std::sin(head_yaw_rad)));
    return e;
  }
  throw UsageError("poseError: " + truth.model->id + " has no designated point with a second point");
}

bool hasSecondPoint(const world::ObjectModel& model) {
  for (const auto& pt : model.points)
    if (pt.second_point) return true;
  return false;
}

DecodedPose decodedPose(const DecodedGrasp& g, const RgbdImage& view) {
  DecodedPose d;
  d.p1 = g.robot.position.head<2>();
  if (g.second_point_px) {
    const double depth = depthNear(view, g.second_point_px->x(), g.second_point_px->y());
    if (depth > 0) d.p2 = view.camera.pixelToRobot(g.second_point_px->x(), g.second_point_px->y(), depth).head<2>();
  }
  if (g.object_angle_deg) {
    double depth = view.depthAt(g.pixel.x, g.pixel.y);
    if (!(depth > 0)) depth = view.camera.depthOf(g.robot.position);
    d.head_yaw_rad = view.camera.imageAngleToRobotYaw(*g.object_angle_deg, g.pixel.x, g.pixel.y, depth);
  }
  return d;
}

int nearestInstance(const world::Scene& scene, const std::string& id, const Eigen::Vector2d& near) {
  int best = -1;
  double nearest = 1e18;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& o = scene.objects[i];
    if (o.model->id != id || o.model->points.empty()) continue;
    const double dist = (o.pose.toRobot(o.model->points.front().position).head<2>() - near).norm();
    if (dist < nearest) { nearest = dist; best = int(i); }
  }
  return best;
}

}  // namespace fewgrasp::execution
