#pragma once
/// @file One CSV field, quoted where it needs to be (RFC 4180).
#include <string>

namespace fewgrasp {

/// `s` as one CSV field: unchanged unless it holds a comma, a double quote or a line break;
/// then in double quotes, with each double quote doubled. Policy labels such as
/// "IGML-P, 5 steps" would otherwise split into two columns.
std::string csvField(const std::string& s);

}  // namespace fewgrasp
