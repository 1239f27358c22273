#pragma once
/// @file Choosing a feasible grasp before the arm moves: the decoded candidates in order of
/// confidence, each checked in the depth image (an opening within the stroke that clears both
/// fingers) and by the planner (IK, approach, straight descent, the whole pick and place), and
/// refined locally (small shifts and turns) where its own pose is blocked. A refused candidate
/// changes nothing: nothing is executed until one is accepted.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/rgbd_image.h"
#include "fewgrasp/execution/grasp_command.h"
#include "fewgrasp/execution/gripper.h"
#include "fewgrasp/planning/motion_planner.h"

namespace fewgrasp::execution {

/// The grasps of `branch` with score >= threshold, most confident first (equal scores keep the
/// decoder's order), without those closer than `exclusion_px` to any of `excluded`.
std::vector<const DecodedGrasp*> rankedGrasps(const std::vector<DecodedGrasp>& grasps, int branch, double threshold,
                                              const std::vector<Eigen::Vector2d>& excluded = {},
                                              double exclusion_px = 0);

/// A local change of a decoded grasp: the grasp centre moved along the closing direction and
/// across it (metres at the grasp's depth), the closing direction turned (degrees).
struct Refinement {
  double along_m = 0, across_m = 0, turn_deg = 0;
  std::string describe() const;  ///< "turned +12 deg", "moved 8 mm across", ...
};

/// The refinements tried, in order: turns of 12 and 20 degrees and moves of 8 and 16 mm
/// across the closing direction (along the object), 5 mm along it; all within the success
/// metric's tolerance (rotation 24 degrees, position 2 map cells, about 3 cm at the table).
std::vector<Refinement> defaultRefinements();

/// `grasp` changed by `r` as seen in `view`: its pixel, image angle and robot pose (from the
/// depth at the new pixel, the nearest reading within `depth_search_px`); width and score
/// unchanged. nullopt when the new pixel has no depth near it or lies outside the image.
std::optional<DecodedGrasp> refineGrasp(const DecodedGrasp& grasp, const Refinement& r, const RgbdImage& view,
                                        double depth_search_px);

/// How candidates are searched.
struct FeasibilityOptions {
  int max_candidates = 8;     ///< candidates tested per look at most
  bool check_fingers = true;  ///< refuse a pose no opening within the stroke clears in depth
  bool refine = true;         ///< try refinements of a refused candidate before the next one
  std::vector<Refinement> refinements = defaultRefinements();
};

/// Where the object is released for a given command: the TCP's x, y and the gripper yaw.
struct PlaceTarget {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  double yaw_rad = 0;
};
using PlaceFor = std::function<PlaceTarget(const DecodedGrasp&, const InstanceGrasp&)>;

/// The accepted candidate.
struct FeasibleGrasp {
  DecodedGrasp grasp;     ///< as executed (refined, when a refinement was needed)
  InstanceGrasp command;  ///< the arm command
  PlaceTarget place;
  int rank = 0;           ///< its index among the candidates searched (0 = the most confident)
  std::optional<Refinement> refinement;
};

/// Why one candidate (and each of its refinements) was refused.
struct Refusal {
  int rank = 0;
  std::string cause;   ///< "no_depth", "fingers_blocked" or "plan_<status>" of the decoded pose
  std::string reason;  ///< one line: what blocked it
};

/// The outcome of a search: the first feasible candidate, if any, and the refusals before it.
struct CandidateSearch {
  std::optional<FeasibleGrasp> chosen;
  std::vector<Refusal> refusals;
  int plans = 0;  ///< planner calls made
};

/// Tests `candidates` in order: each pose (the decoded one, then its refinements) gets a
/// command (graspCommand), the finger check in depth (clearOpening within the stroke; with
/// check_fingers), then a plan to `place` at height `place_z` (with a planner; seeds
/// seed, seed + 1, ...). The first pose that passes is returned; nothing is executed here.
CandidateSearch findFeasibleGrasp(const std::vector<const DecodedGrasp*>& candidates, const RgbdImage& view,
                                  const GripperModel& gripper, const CommandOptions& command,
                                  const MotionPlanner* planner, const PlaceFor& place, double place_z,
                                  std::uint64_t seed, const FeasibilityOptions& options);

}  // namespace fewgrasp::execution
