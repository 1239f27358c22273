#include "fewgrasp/scene/scene_source.h"

#include <string>

#include "fewgrasp/core/error.h"

namespace fewgrasp {
// Out-of-line destructors: one vtable and type_info, in libfewgrasp (see policy.cpp).
Environment::~Environment() = default;

void Environment::selectInSequence(int i) { checkSequenceIndex(i); }

void Environment::checkSequenceIndex(int i) const {
  if (i < 0 || i >= sequenceLength())
    throw UsageError("environment " + id() + ": target " + std::to_string(i) + " of a sequence of " +
                     std::to_string(sequenceLength()));
}
SceneSource::~SceneSource() = default;
}  // namespace fewgrasp
