#include "fewgrasp/core/grasp.h"

#include <cmath>

namespace fewgrasp {

double wrapGraspAngleDeg(double a) {
  double r = std::fmod(a, 180.0);
  if (r < 0) r += 180.0;
  return r >= 180.0 ? 0.0 : r;
}

double graspAngleDistanceDeg(double a, double b) {
  const double d = std::fabs(wrapGraspAngleDeg(a) - wrapGraspAngleDeg(b));
  return std::min(d, 180.0 - d);
}

}  // namespace fewgrasp
