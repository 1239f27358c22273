#pragma once
/// @file CSV fields (RFC 4180): one field quoted where it needs to be, and one line split back.
#include <string>
#include <string_view>
#include <vector>

namespace fewgrasp {

/// `s` as one CSV field: unchanged unless it holds a comma, a double quote or a line break;
/// then in double quotes, with each double quote doubled. Policy labels such as
/// "IGML-P, 5 steps" would otherwise split into two columns.
std::string csvField(const std::string& s);

/// The fields of one CSV line (without its line break), the inverse of csvField: a field in
/// double quotes may hold commas, and "" inside it is one double quote. "a,,b" gives three
/// fields, a trailing comma an empty last one.
std::vector<std::string> splitCsvLine(std::string_view line);

}  // namespace fewgrasp
