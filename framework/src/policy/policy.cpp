#include "fewgrasp/policy/policy.h"

namespace fewgrasp {
// Out-of-line destructor: the vtable and type_info live in libfewgrasp, so dynamic_cast
// across plugin libraries loaded with RTLD_LOCAL agrees on one type.
Policy::~Policy() = default;
}  // namespace fewgrasp
