#pragma once
/// @file Reading a YAML scalar as a number: the one rule every YAML reader of fewgrasp uses.
#include <string>

namespace fewgrasp {

/// Reads YAML scalar text as a double: the whole text must be a number. "nan" and "inf" are
/// numbers here; whether they are acceptable is the reader's call (plugin::numberProblem for
/// parameters refuses them, and so do the dataset readers). False for empty text, trailing
/// characters or overflow.
bool parseNumber(const std::string& text, double& out);

}  // namespace fewgrasp
