#pragma once
/// @file The one check every number of a plugin parameter passes: finite, then in range.
#include <string>

#include "fewgrasp/plugin/params.h"

namespace fewgrasp::plugin {

/// Why `x` is not an acceptable value of `spec`, or "" if it is. NaN compares false with every
/// bound, so it passed each range check and acted as a value; infinity passed wherever a range
/// has no upper bound. Both are refused for every number (each list element too), whatever the
/// spec's bounds: "is not a finite number", then "is out of range" for min/max.
std::string numberProblem(const ParamSpec& spec, double x);

}  // namespace fewgrasp::plugin
