#include "fewgrasp/scene/scene_source.h"

namespace fewgrasp {
// Out-of-line destructors: one vtable and type_info, in libfewgrasp (see policy.cpp).
Environment::~Environment() = default;
SceneSource::~SceneSource() = default;
}  // namespace fewgrasp
