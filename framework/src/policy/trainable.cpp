#include "fewgrasp/policy/trainable.h"

namespace fewgrasp {

// Out of line so that the type information lives in libfewgrasp alone: `fewgrasp train`
// finds the interface by dynamic_cast across the plugin boundary.
TrainablePolicy::~TrainablePolicy() = default;

}  // namespace fewgrasp
