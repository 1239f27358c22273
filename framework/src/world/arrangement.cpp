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
  nonneg("gap_n_m", gap_n_m, 0.2);
  nonneg("gap_c_m", gap_c_m, 0.2);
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
constexpr uchar kOccupied = 1, kTargetZone = 2;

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

class Grid {
 public:
  explicit Grid(const TableBox& b)
      : box_(b), cols_(int(std::ceil((b.y1 - b.y0) / kCell))), rows_(int(std::ceil((b.x1 - b.x0) / kCell))),
        occ_(rows_, cols_, CV_8UC1, cv::Scalar(0)), height_(rows_, cols_, CV_32FC1, cv::Scalar(0)) {}

  cv::Point cell(const Eigen::Vector2d& p) const {
    return {int(std::lround((p.y() - box_.y0) / kCell * 8)), int(std::lround((p.x() - box_.x0) / kCell * 8))};
  }
  // Footprint of an object at a pose, dilated by `grow` metres, as a mask over the grid.
  cv::Mat footprint(const ObjectModel& m, const Pose2& pose, double grow) const {
    cv::Mat mask(rows_, cols_, CV_8UC1, cv::Scalar(0));
    std::vector<std::vector<cv::Point>> polys;
    for (const auto& part : m.parts) {
      std::vector<cv::Point> pl;
      for (const auto& v : part.outline) pl.push_back(cell(pose.toRobot(v).head<2>()));
      polys.push_back(std::move(pl));
    }
    cv::fillPoly(mask, polys, cv::Scalar(255), cv::LINE_8, 3);
    const int r = int(std::ceil(grow / kCell));
    if (r > 0) cv::dilate(mask, mask, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * r + 1, 2 * r + 1}));
    return mask;
  }
  // Zones the fingers need around a target's designated point.
  void addFingerZones(cv::Mat& mask, const ObjectModel& m, const Pose2& pose, int point) const {
    const auto& dp = m.points[std::size_t(point)];
    const Eigen::Vector2d c = pose.toRobot(dp.position).head<2>();
    if (dp.any_angle) {
      cv::circle(mask, cell(c), int((dp.width_m / 2 + 0.014) / kCell * 8), cv::Scalar(255), cv::FILLED, cv::LINE_8, 3);
      return;
    }
    const Eigen::Vector2d d = pose.direction(dp.closing_angle_rad);
    for (double s : {-1.0, 1.0}) {
      const Eigen::Vector2d f = c + s * (dp.width_m / 2 + 0.006) * d;
      cv::circle(mask, cell(f), int(0.011 / kCell * 8), cv::Scalar(255), cv::FILLED, cv::LINE_8, 3);
    }
  }
  bool overlaps(const cv::Mat& mask, uchar what_min) const {
    for (int r = 0; r < rows_; ++r) {
      const auto* m = mask.ptr<uchar>(r);
      const auto* o = occ_.ptr<uchar>(r);
      for (int c = 0; c < cols_; ++c)
        if (m[c] && o[c] >= what_min) return true;
    }
    return false;
  }
  double maxHeightUnder(const cv::Mat& mask) const {
    double h = 0;
    cv::minMaxLoc(height_, nullptr, &h, nullptr, nullptr, mask);
    return h;
  }
  void mark(const cv::Mat& mask, uchar value) { occ_.setTo(value, mask & (occ_ < value)); }
  void raise(const ObjectModel& m, const Pose2& pose) {
    for (const auto& part : m.parts) {
      cv::Mat mask(rows_, cols_, CV_8UC1, cv::Scalar(0));
      std::vector<cv::Point> pl;
      for (const auto& v : part.outline) pl.push_back(cell(pose.toRobot(v).head<2>()));
      cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{pl}, cv::Scalar(255), cv::LINE_8, 3);
      const float top = float(pose.base_z + part.profile.bottom_m + part.profile.height_m);
      cv::Mat higher = mask & (height_ < top);
      height_.setTo(top, higher);
    }
  }
  const TableBox& box() const { return box_; }

 private:
  TableBox box_;
  int cols_, rows_;
  cv::Mat occ_, height_;
};

bool samplePose(const ObjectModel& m, const TableBox& b, double margin, Rng& rng, Pose2& pose) {
  const double r = m.radius() + margin;
  if (b.x1 - b.x0 < 2 * r || b.y1 - b.y0 < 2 * r) return false;
  pose.x = rng.uniform(b.x0 + r, b.x1 - r);
  pose.y = rng.uniform(b.y0 + r, b.y1 - r);
  pose.yaw_rad = rng.uniform(-M_PI, M_PI);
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
      cv::Mat probe = grid.footprint(m, pose, std::max(gap, opt.target_clearance_m));
      if (grid.overlaps(probe, kOccupied)) continue;
      cv::Mat zone = grid.footprint(m, pose, opt.target_clearance_m);
      grid.addFingerZones(zone, m, pose, req.target_points[t]);
      grid.mark(zone, kTargetZone);
      grid.raise(m, pose);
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
      cv::Mat fp = grid.footprint(m, pose, gap);
      if (req.clutter == Clutter::Dense) {
        // Dense clutter: may rest on other distractors, never on or against a target.
        if (grid.overlaps(fp, kTargetZone)) continue;
        pose.base_z = grid.maxHeightUnder(fp);
        if (pose.base_z > opt.max_stack_m) continue;
      } else if (grid.overlaps(fp, kOccupied)) {
        continue;
      }
      grid.mark(gap > 0 ? grid.footprint(m, pose, 0.0) : fp, kOccupied);
      grid.raise(m, pose);
      out.scene.add(req.distractor_pool[di], pose);
      out.distractors.push_back(di);
      break;
    }
  }
  return out;
}

}  // namespace fewgrasp::world
