#include "fewgrasp/planning/motion_planner.h"

namespace fewgrasp {
// Out-of-line destructor: one vtable and type_info, in libfewgrasp (see policy.cpp).
MotionPlanner::~MotionPlanner() = default;
}  // namespace fewgrasp
