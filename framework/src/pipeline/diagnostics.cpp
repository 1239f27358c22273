#include "fewgrasp/pipeline/diagnostics.h"

namespace fewgrasp {

std::string Diagnostic::format() const {
  std::string s = file.string();
  if (line > 0) s += ":" + std::to_string(line);
  if (line > 0 && column > 0) s += ":" + std::to_string(column);
  s += ": ";
  if (!key.empty()) s += key + ": ";
  return s + message;
}

namespace {
std::string joinDiagnostics(const std::vector<Diagnostic>& ds) {
  std::string out;
  for (const auto& d : ds) out += (out.empty() ? "" : "\n") + d.format();
  return out;
}
}  // namespace

ValidationError::ValidationError(std::vector<Diagnostic> ds)
    : InputError(joinDiagnostics(ds)), diagnostics_(std::move(ds)) {}

}  // namespace fewgrasp
