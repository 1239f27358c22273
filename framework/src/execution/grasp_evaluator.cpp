#include "fewgrasp/execution/grasp_evaluator.h"

namespace fewgrasp::execution {

// Defined here so that the interface's type_info lives in libfewgrasp (dynamic_cast across plugins).
GraspEvaluator::~GraspEvaluator() = default;

}  // namespace fewgrasp::execution
