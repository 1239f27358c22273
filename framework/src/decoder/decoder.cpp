#include "fewgrasp/decoder/decoder.h"

namespace fewgrasp {
// Out-of-line destructor: one vtable and type_info, in libfewgrasp (see policy.cpp).
Decoder::~Decoder() = default;
}  // namespace fewgrasp
