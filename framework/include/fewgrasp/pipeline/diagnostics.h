#pragma once
/// @file Validation problems with file, line, key path, value and expectation.
#include <filesystem>
#include <string>
#include <vector>

#include "fewgrasp/core/error.h"

namespace fewgrasp {

/// One problem found in an input file.
struct Diagnostic {
  std::filesystem::path file;
  int line = 0;    ///< 1-based; 0 if unknown
  int column = 0;  ///< 1-based; 0 if unknown
  std::string key; ///< key path, e.g. "policy.params.threshold"
  std::string message;
  /// "pipeline.yaml:12:5: policy.params.threshold: value 1.5 is out of range; expected ..."
  std::string format() const;
};

/// Every problem of a file at once; what() holds one formatted line per problem.
class ValidationError : public InputError {
 public:
  explicit ValidationError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace fewgrasp
