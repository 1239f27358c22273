#pragma once
/// @file Private: what yaml-cpp accepts but a fewgrasp file may not hold (duplicate keys,
/// a second document, unknown tags), found from the parser's events.
#include <filesystem>
#include <string>
#include <vector>

#include "fewgrasp/pipeline/diagnostics.h"

namespace fewgrasp {

/// Every duplicate key (naming both lines), every document after the first and every tag
/// outside YAML's core schema in `text`. yaml-cpp keeps duplicate keys and lets the first win,
/// reads only the first document and ignores tags, so each of these would silently change what
/// the file means. Works on the event stream, so aliases are not expanded (time is linear in
/// the text). Throws YAML::Exception on a syntax error.
std::vector<Diagnostic> strictnessProblems(const std::string& text, const std::filesystem::path& file);

}  // namespace fewgrasp
