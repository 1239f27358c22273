#include "fewgrasp/executor/executor.h"

namespace fewgrasp {
// Out-of-line destructor: one vtable and type_info, in libfewgrasp (see policy.cpp).
Executor::~Executor() = default;
}  // namespace fewgrasp
