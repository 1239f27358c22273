#pragma once
/// @file Ranked, diverse grasp candidates of one branch of grasp-primitive maps: every
/// (cell, orientation) pair is a candidate, suppressed near a better one in position AND angle.
#include <vector>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/grasp_maps.h"

namespace fewgrasp::decoders {

/// How candidates are chosen.
struct CandidateOptions {
  int count = 8;                    ///< candidates returned at most
  double threshold = 0.0;           ///< smallest score a candidate needs
  double min_distance_cells = 2.0;  ///< suppression radius in position (map cells)
  double min_angle_deg = 45.0;      ///< ... and in closing angle (degrees, 180-degree symmetric)
};

/// Candidates of `branch`, best first. A candidate is a map cell with one orientation bin: its
/// score is the mean of that bin's value and the cell's best width value (the paper's
/// confidence, eq. of §III-F, with the orientation fixed), its width the cell's best width
/// class. A candidate is dropped when a better kept one lies within min_distance_cells AND
/// within min_angle_deg of its angle, so one spot can give two closing directions and one
/// direction several spots. Ties go to the first cell in row-major order, then the lower bin.
/// Throws UsageError for maps that are not grasp primitives or a missing branch.
std::vector<PlanarGrasp> primitiveCandidates(const GraspMaps& maps, int branch, const CandidateOptions& options);

/// True when `a` lies within `min_distance_cells` of `b` (in cells of `maps`) and within
/// `min_angle_deg` of its closing angle: the two are the same candidate for suppression.
bool sameCandidate(const GraspMaps& maps, const PlanarGrasp& a, const PlanarGrasp& b, double min_distance_cells,
                   double min_angle_deg);

}  // namespace fewgrasp::decoders
