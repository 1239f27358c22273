#include "fewgrasp/world/arrangement.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/error.h"

namespace fewgrasp::world {

void ArrangementOptions::validate() const {
  std::ostringstream s;
  auto range = [&](const char* name, const std::array<int, 2>& r) {
    if (r[0] < 0 || r[1] < r[0] || r[1] > 200)
      s << "scenes." << name << " = [" << r[0] << ", " << r[1] << "]; expected 0 <= min <= max <= 200; ";
  };
  range("distractors_n", distractors_n);
  range("distractors_c", distractors_c);
  range("distractors_d", distractors_d);
  auto nonneg = [&](const char* name, double v, double hi) {
    if (!(v >= 0 && v <= hi)) s << "scenes." << name << " = " << v << "; expected a value in [0, " << hi << "]; ";
  };
  nonneg("gap_n_m", gap_n_m, 0.1);
  nonneg("gap_c_m", gap_c_m, 0.1);
  nonneg("target_clearance_m", target_clearance_m, 0.1);
  nonneg("margin_m", margin_m, 0.1);
  nonneg("max_stack_m", max_stack_m, 0.3);
  if (attempts_per_object < 1) s << "scenes.attempts_per_object = " << attempts_per_object << "; expected at least 1; ";
  const auto m = s.str();
  if (!m.empty()) throw InputError(m.substr(0, m.size() - 2));
}

std::array<int, 2> ArrangementOptions::distractors(Clutter c) const {
  return c == Clutter::NonCluttered ? distractors_n : c == Clutter::Cluttered ? distractors_c : distractors_d;
}

namespace {

constexpr double kCell = 0.002;  // occupancy grid resolution (m)
constexpr double kDistanceReach = 0.1;  // gaps and clearances are validated up to this (m)

// The table region seen by the camera, as an axis-aligned box in the robot frame.
struct TableBox {
  double x0, x1, y0, y1;
};

TableBox visibleTable(const CameraModel& cam) {
  const auto& k = cam.intrinsics();
  const Eigen::Vector3d c = cam.robotFromCamera().translation();
  TableBox b{1e9, -1e9, 1e9, -1e9};
  for (double u : {0.0, double(k.width - 1)})
    for (double v : {0.0, double(k.height - 1)}) {
      const Eigen::Vector3d d = cam.pixelToRobot(u, v, 1.0) - c;
      const Eigen::Vector3d p = c + d * (-c.z() / d.z());
      b.x0 = std::min(b.x0, p.x()); b.x1 = std::max(b.x1, p.x());
      b.y0 = std::min(b.y0, p.y()); b.y1 = std::max(b.y1, p.y());
    }
  // The box of the four corners overestimates for a tilted camera; shrink to the inner box.
  return b;
}

// Occupancy of the visible table at kCell resolution. Gaps are tested with a distance
// transform of the occupied cells (exact and cheap) instead of dilating every candidate.
class Grid {
 public:
  explicit Grid(const TableBox& b)
      : box_(b), cols_(int(std::ceil((b.y1 - b.y0) / kCell))), rows_(int(std::ceil((b.x1 - b.x0) / kCell))),
        occ_(rows_, cols_, CV_8UC1, cv::Scalar(0)), zone_(rows_, cols_, CV_8UC1, cv::Scalar(0)),
        height_(rows_, cols_, CV_32FC1, cv::Scalar(0)), dist_(rows_, cols_, CV_32FC1, cv::Scalar(1e6)) {}

  // Fixed-point (3 fractional bits) grid coordinates: column from y, row from x.
  cv::Point cell(const Eigen::Vector2d& p) const {
    return {int(std::lround((p.y() - box_.y0) / kCell * 8)), int(std::lround((p.x() - box_.x0) / kCell * 8))};
  }

  /// A footprint: the cells under an object (or a part) within a region of interest.
  struct Footprint {
    cv::Rect roi;
    cv::Mat mask;  // roi-sized
    bool empty() const { return roi.area() == 0; }
  };

  Footprint footprint(const ObjectModel& m, const Pose2& pose, int only_part = -1, int pad = 1) const {
    std::vector<std::vector<cv::Point>> polys;
    int x0 = INT32_MAX, y0 = INT32_MAX, x1 = INT32_MIN, y1 = INT32_MIN;
    for (std::size_t pi = 0; pi < m.parts.size(); ++pi) {
      if (only_part >= 0 && int(pi) != only_part) continue;
      std::vector<cv::Point> pl;
      for (const auto& v : m.parts[pi].outline) {
        const cv::Point c = cell(pose.toRobot(v).head<2>());
        pl.push_back(c);
        x0 = std::min(x0, c.x >> 3); x1 = std::max(x1, c.x >> 3);
        y0 = std::min(y0, c.y >> 3); y1 = std::max(y1, c.y >> 3);
      }
      polys.push_back(std::move(pl));
    }
    Footprint f;
    f.roi = cv::Rect(x0 - pad, y0 - pad, x1 - x0 + 2 * pad + 1, y1 - y0 + 2 * pad + 1) & cv::Rect(0, 0, cols_, rows_);
    if (f.roi.area() == 0) return f;
    f.mask = cv::Mat(f.roi.size(), CV_8UC1, cv::Scalar(0));
    const cv::Point off(-f.roi.x * 8, -f.roi.y * 8);
    for (auto& pl : polys)
      for (auto& p : pl) p += off;
    // One call per part: fillPoly with several polygons uses the even-odd rule.
    for (const auto& pl : polys) cv::fillPoly(f.mask, std::vector<std::vector<cv::Point>>{pl}, cv::Scalar(255), cv::LINE_8, 3);
    return f;
  }

  /// True if any footprint cell lies closer than `gap` metres to an occupied cell.
  bool tooClose(const Footprint& f, double gap) const {
    const float limit = float(gap / kCell);
    for (int r = 0; r < f.roi.height; ++r) {
      const auto* m = f.mask.ptr<uchar>(r);
      const auto* d = dist_.ptr<float>(r + f.roi.y) + f.roi.x;
      for (int c = 0; c < f.roi.width; ++c)
        if (m[c] && d[c] <= limit) return true;
    }
    return false;
  }
  /// True if the footprint touches a target's zone (its clearance and finger zones).
  bool inTargetZone(const Footprint& f) const {
    for (int r = 0; r < f.roi.height; ++r) {
      const auto* m = f.mask.ptr<uchar>(r);
      const auto* z = zone_.ptr<uchar>(r + f.roi.y) + f.roi.x;
      for (int c = 0; c < f.roi.width; ++c)
        if (m[c] && z[c]) return true;
    }
    return false;
  }
  double maxHeightUnder(const Footprint& f) const {
    double h = 0;
    cv::minMaxLoc(height_(f.roi), nullptr, &h, nullptr, nullptr, f.mask);
    return h;
  }
  /// Marks an object as placed: occupancy, distances, heights.
  void place(const ObjectModel& m, const Pose2& pose) {
    for (int pi = 0; pi < int(m.parts.size()); ++pi) {
      const Footprint f = footprint(m, pose, pi);
      if (f.empty()) continue;
      occ_(f.roi).setTo(255, f.mask);
      const auto& part = m.parts[std::size_t(pi)];
      const float top = float(pose.base_z + part.profile.bottom_m + part.profile.height_m);
      cv::Mat h = height_(f.roi);
      h.setTo(top, f.mask & (h < top));
    }
    // Distances to the new object only matter up to the largest gap tested (well under
    // kDistanceReach), so update them in a window around it rather than over the whole table.
    const Footprint all = footprint(m, pose, -1, int(std::ceil(kDistanceReach / kCell)));
    if (all.empty()) return;
    cv::Mat freeCells = all.mask == 0, local;
    cv::distanceTransform(freeCells, local, cv::DIST_L2, cv::DIST_MASK_5);
    cv::Mat d = dist_(all.roi);
    cv::min(d, local, d);
  }
  /// Reserves a target's clearance and the zones its fingers need at its designated point.
  void reserveTarget(const ObjectModel& m, const Pose2& pose, int point, double clearance) {
    const Footprint f = footprint(m, pose, -1, int(std::ceil(clearance / kCell)) + 1);
    if (!f.empty()) {
      // Cells within `clearance` of the footprint (a distance transform is far cheaper than
      // dilating with a large disc).
      cv::Mat outside = f.mask == 0, dist;
      cv::distanceTransform(outside, dist, cv::DIST_L2, cv::DIST_MASK_5);
      zone_(f.roi).setTo(255, dist <= float(clearance / kCell));
    }
    const auto& dp = m.points[std::size_t(point)];
    const Eigen::Vector2d c = pose.toRobot(dp.position).head<2>();
    if (dp.any_angle) {
      cv::circle(zone_, cell(c), int((dp.width_m / 2 + 0.014) / kCell * 8), cv::Scalar(255), cv::FILLED, cv::LINE_8, 3);
      return;
    }
    const Eigen::Vector2d d = pose.direction(dp.closing_angle_rad);
    for (double s : {-1.0, 1.0}) {
      const Eigen::Vector2d p = c + s * (dp.width_m / 2 + 0.006) * d;
      cv::circle(zone_, cell(p), int(0.011 / kCell * 8), cv::Scalar(255), cv::FILLED, cv::LINE_8, 3);
    }
  }

 private:
  TableBox box_;
  int cols_, rows_;
  cv::Mat occ_, zone_, height_, dist_;
};

// A random pose whose footprint lies inside the table box: the object's extent centre is
// drawn uniformly where its bounding circle fits, then the origin follows from the yaw.
bool samplePose(const ObjectModel& m, const TableBox& b, double margin, Rng& rng, Pose2& pose) {
  const double r = m.extentRadius() + margin;
  if (b.x1 - b.x0 < 2 * r || b.y1 - b.y0 < 2 * r) return false;
  const double cx = rng.uniform(b.x0 + r, b.x1 - r);
  const double cy = rng.uniform(b.y0 + r, b.y1 - r);
  pose.yaw_rad = rng.uniform(-M_PI, M_PI);
  const Eigen::Vector2d c = m.extentCentre();
  const double cs = std::cos(pose.yaw_rad), sn = std::sin(pose.yaw_rad);
  pose.x = cx - (cs * c.x() - sn * c.y());
  pose.y = cy - (sn * c.x() + cs * c.y());
  pose.base_z = 0;
  return true;
}

}  // namespace

Arrangement arrange(const ArrangementRequest& req, const ArrangementOptions& opt, const CameraModel& camera, Rng& rng) {
  if (req.targets.size() != req.target_points.size())
    throw UsageError("arrange: " + std::to_string(req.targets.size()) + " targets but " +
                     std::to_string(req.target_points.size()) + " target points");
  Arrangement out;
  const TableBox box = visibleTable(camera);
  Grid grid(box);
  const double gap = req.clutter == Clutter::NonCluttered ? opt.gap_n_m
                     : req.clutter == Clutter::Cluttered  ? opt.gap_c_m
                                                          : 0.0;

  // Targets first: apart from each other, with their clearance and finger zones kept free.
  for (std::size_t t = 0; t < req.targets.size(); ++t) {
    const ObjectModel& m = *req.targets[t];
    bool placed = false;
    for (int a = 0; a < opt.attempts_per_object && !placed; ++a) {
      Pose2 pose;
      if (!samplePose(m, box, opt.margin_m, rng, pose)) break;
      const auto fp = grid.footprint(m, pose);
      if (grid.tooClose(fp, std::max(gap, opt.target_clearance_m)) || grid.inTargetZone(fp)) continue;
      grid.reserveTarget(m, pose, req.target_points[t], opt.target_clearance_m);
      grid.place(m, pose);
      out.scene.add(req.targets[t], pose);
      placed = true;
    }
    if (!placed) {
      out.status = ArrangementStatus::TargetsDidNotFit;
      return out;
    }
  }

  // Distractors: as many as asked (or drawn), from the pool in random order.
  int want = req.distractors;
  if (want < 0) {
    const auto r = opt.distractors(req.clutter);
    want = int(rng.integer(r[0], r[1]));
  }
  want = std::min<int>(want, int(req.distractor_pool.size()));
  const auto order = rng.permutation(req.distractor_pool.size());
  for (std::size_t oi = 0; oi < order.size() && int(out.distractors.size()) < want; ++oi) {
    const std::size_t di = order[oi];
    const ObjectModel& m = *req.distractor_pool[di];
    for (int a = 0; a < opt.attempts_per_object; ++a) {
      Pose2 pose;
      if (!samplePose(m, box, opt.margin_m, rng, pose)) break;
      const auto fp = grid.footprint(m, pose);
      if (grid.inTargetZone(fp)) continue;
      if (req.clutter == Clutter::Dense) {
        // Dense clutter: may rest on other distractors, never on or against a target.
        pose.base_z = grid.maxHeightUnder(fp);
        if (pose.base_z > opt.max_stack_m) continue;
      } else if (grid.tooClose(fp, gap)) {
        continue;
      }
      grid.place(m, pose);
      out.scene.add(req.distractor_pool[di], pose);
      out.distractors.push_back(di);
      break;
    }
  }
  return out;
}

}  // namespace fewgrasp::world
