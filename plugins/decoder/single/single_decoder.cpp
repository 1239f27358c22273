#include "single_decoder.h"

#include <algorithm>
#include <cmath>

#include "fewgrasp/core/error.h"
#include "fewgrasp/evaluation/primitive_decoding.h"
#include "primitive_candidates.h"

namespace fewgrasp::decoders {
namespace {

/// Depth at a pixel, or the nearest valid reading within `radius` px (depth holes at object
/// edges are common); 0 if there is none.
double validDepth(const RgbdImage& image, double u, double v, double radius) {
  const double d0 = image.depthAt(u, v);
  if (d0 > 0) return d0;
  double best = 0, best_dist = 1e9;
  const int r = int(std::ceil(radius));
  for (int dv = -r; dv <= r; ++dv)
    for (int du = -r; du <= r; ++du) {
      const double dist = std::hypot(du, dv);
      if (dist > radius || dist >= best_dist) continue;
      const int uu = int(std::lround(u)) + du, vv = int(std::lround(v)) + dv;
      if (uu < 0 || vv < 0 || uu >= image.width() || vv >= image.height()) continue;
      const float d = image.depth.at<float>(vv, uu);
      if (d > 0) { best = d; best_dist = dist; }
    }
  return best;
}

// Distance of two grasps in map cells.
double cellDistance(const GraspMaps& maps, const PlanarGrasp& a, const PlanarGrasp& b) {
  return std::hypot((a.x - b.x) / maps.cellWidthPx(), (a.y - b.y) / maps.cellHeightPx());
}

}  // namespace

plugin::ParamSchema SingleDecoder::schema() {
  plugin::ParamSchema s;
  s.number("threshold", 0.0, "minimum raw confidence score S (before any calibration) to return a grasp (0 = always the best)").range(0, 1);
  s.integer("max_instances", 1, "grasps per branch: 1 = the argmax; more = confidence peaks, best first").range(1, 100);
  s.number("min_distance_cells", 3.0, "non-maximum suppression: minimum distance between two peaks, in map cells").atLeast(0);
  // Not in the paper, whose branches are decoded independently (0 here): o1 and o2 are two
  // different objects, yet most failures of the shipped IGML models were both branches on the
  // same one (docs/RESULTS.md). 3, 4 and 5 cells gave the same Table I; 7 a little less.
  s.number("branch_separation_cells", 4.0,
           "o1 and o2 are different objects: a branch whose best cell lies closer than this to a better-scoring "
           "branch's takes its best cell this far away, and with max_instances > 1 drops its peaks that close to "
           "that branch's best (0 = branches independent, as in the paper)").atLeast(0);
  // Executors test candidates for feasibility before the arm moves (docs/executors.md): the
  // best grasp's finger may come down on a neighbour where a nearby spot or another closing
  // direction would not. 0 keeps the decoder's output exactly as it was before candidates.
  s.integer("candidates", 0,
            "grasps per branch including those above, filled with ranked candidates that differ from every better "
            "one in position (candidate_distance_cells) or closing angle (candidate_angle_deg); 0 = none")
      .range(0, 200);
  s.number("candidate_distance_cells", 2.0, "candidates closer than this (map cells) ...").atLeast(0);
  s.number("candidate_angle_deg", 45.0, "... and closer than this in closing angle to a better one are suppressed")
      .range(0, 90);
  s.path("calibration", std::string(""),
         "confidence calibration of the policy's checkpoint (e.g. igml_p.calibration.yaml beside igml_p.pt, written "
         "by fewgrasp calibrate): returned scores are probabilities that the grasp is right; empty = raw confidence");
  s.number("depth_search_px", 6.0, "where the depth image has no reading at a grasp, use the nearest one within this radius").atLeast(0);
  return s;
}

SingleDecoder::SingleDecoder(const plugin::Params& p)
    : threshold_(p.get<double>("threshold")),
      max_instances_(p.get<int>("max_instances")),
      min_distance_cells_(p.get<double>("min_distance_cells")),
      branch_separation_cells_(p.get<double>("branch_separation_cells")),
      depth_search_px_(p.get<double>("depth_search_px")),
      candidates_(p.get<int>("candidates")),
      candidate_distance_cells_(p.get<double>("candidate_distance_cells")),
      candidate_angle_deg_(p.get<double>("candidate_angle_deg")) {
  if (const auto file = p.path("calibration"); !file.empty())
    calibration_ = std::make_shared<const ScoreCalibration>(readCalibration(file));
}

void SingleDecoder::addCandidates(const GraspMaps& maps, int b, const std::vector<PlanarGrasp>& best, bool separate,
                                  std::vector<PlanarGrasp>& grasps) const {
  CandidateOptions o;
  // Some are dropped below (covered by a grasp of the list, or on another branch's object).
  o.count = 4 * candidates_ + int(grasps.size());
  o.threshold = threshold_;
  o.min_distance_cells = candidate_distance_cells_;
  o.min_angle_deg = candidate_angle_deg_;
  const std::size_t first_candidate = grasps.size();
  const int branches = int(maps.branches.size());
  for (const PlanarGrasp& c : primitiveCandidates(maps, b, o)) {
    if (int(grasps.size()) >= candidates_) break;
    bool keep = true;
    for (const PlanarGrasp& g : grasps)
      keep = keep && !sameCandidate(maps, c, g, candidate_distance_cells_, candidate_angle_deg_);
    // With separation, the object a better-scoring branch holds is not this branch's.
    for (int o2 = 0; o2 < branches && keep && separate; ++o2) {
      const PlanarGrasp& other = best[std::size_t(o2)];
      const PlanarGrasp& mine = best[std::size_t(b)];
      const bool outscores = other.score > mine.score || (other.score == mine.score && o2 < b);
      if (o2 != b && outscores && cellDistance(maps, c, other) < branch_separation_cells_) keep = false;
    }
    if (keep) grasps.push_back(c);
  }
  // Best first within the branch: the grasps above the candidates may score lower than some.
  if (grasps.size() > 1)
    std::stable_sort(grasps.begin() + (first_candidate > 0 ? 1 : 0), grasps.end(),
                     [](const PlanarGrasp& x, const PlanarGrasp& y) { return x.score > y.score; });
}

std::vector<DecodedGrasp> SingleDecoder::decode(const GraspMaps& maps, const RgbdImage& image) const {
  if (maps.encoding != MapEncoding::GraspPrimitives)
    throw UsageError("single decoder: it reads grasp-primitive maps (IGML); these maps are quality/angle/width maps");
  std::vector<DecodedGrasp> out;
  const int branches = int(maps.branches.size());
  const bool separate = branch_separation_cells_ > 0 && branches > 1;
  // The best grasp of each branch: with separation the separated one, else the argmax
  // (needed only for one grasp per branch: independent peaks come from primitivePeaks).
  std::vector<PlanarGrasp> best;
  if (separate) {
    best = evaluation::separatedBestPrimitiveGrasps(maps, branch_separation_cells_);
  } else if (max_instances_ == 1) {
    for (int b = 0; b < branches; ++b) best.push_back(evaluation::bestPrimitiveGrasp(maps, b));
  }
  for (int b = 0; b < branches; ++b) {
    std::vector<PlanarGrasp> grasps;
    if (!separate && max_instances_ > 1) {
      grasps = evaluation::primitivePeaks(maps, b, threshold_, min_distance_cells_, max_instances_);
    } else if (max_instances_ == 1) {
      if (best[std::size_t(b)].score >= threshold_) grasps.push_back(best[std::size_t(b)]);
    } else {
      const PlanarGrasp& first = best[std::size_t(b)];
      // Several instances with separation: the separated best first, then the branch's other
      // peaks, without those near it (suppression) or near the best of a branch that
      // outscores this one (that object is the other branch's).
      if (first.score >= threshold_) grasps.push_back(first);
      for (const PlanarGrasp& p : evaluation::primitivePeaks(maps, b, threshold_, min_distance_cells_, 0)) {
        if (int(grasps.size()) >= max_instances_) break;
        const double from_first = cellDistance(maps, p, first);
        bool keep = from_first > 0 && from_first >= min_distance_cells_;
        for (int o = 0; o < branches && keep; ++o) {
          const PlanarGrasp& other = best[std::size_t(o)];
          const bool outscores = other.score > first.score || (other.score == first.score && o < b);
          if (o != b && outscores && cellDistance(maps, p, other) < branch_separation_cells_) keep = false;
        }
        if (keep) grasps.push_back(p);
      }
    }
    if (candidates_ > int(grasps.size())) addCandidates(maps, b, best, separate, grasps);
    for (const PlanarGrasp& g : grasps) {
      DecodedGrasp d;
      d.branch = b;
      d.pixel = g;
      d.robot.score = g.score;
      // Maps may cover an image of another size than the observation: scale pixels.
      const double su = double(image.width()) / maps.image_size.width, sv = double(image.height()) / maps.image_size.height;
      const double u = g.x * su, v = g.y * sv;
      const double z = validDepth(image, u, v, depth_search_px_);
      if (z > 0) {
        d.robot.position = image.camera.pixelToRobot(u, v, z);
        d.robot.yaw_rad = image.camera.imageAngleToRobotYaw(g.angle_deg, u, v, z);
        d.robot.width_m = image.camera.pixelsToMetres(g.width_px * su, z);
      } else {
        d.robot.score = 0;  // no depth near the grasp: robot fields stay zero, not executable
      }
      out.push_back(d);
    }
  }
  // The checkpoint's calibration maps the confidence to a probability; it keeps the order,
  // so the choice of grasps above (on raw confidence) is the same.
  if (calibration_)
    for (DecodedGrasp& d : out) {
      d.pixel.score = calibration_->apply(d.pixel.score);
      if (d.robot.score > 0) d.robot.score = d.pixel.score;
    }
  return out;
}

}  // namespace fewgrasp::decoders

FEWGRASP_PLUGIN_ENTRY(registerPlugins) {
  registerPlugins.add<fewgrasp::decoders::SingleDecoder>(
      "single", "1.0.0", "IGML three-step inference: best grasp (or peaks) per branch with a confidence threshold",
      fewgrasp::decoders::SingleDecoder::schema());
}
