#pragma once
/// @file Checking a dataset folder: every problem, not just the first.
#include <filesystem>
#include <string>
#include <vector>

namespace fewgrasp::dataset {

/// One problem found by check().
struct CheckProblem {
  std::filesystem::path file;
  int line = 0;          ///< 1-based for YAML files; 0 if not applicable
  std::string message;   ///< names the key, the value and what was expected
  std::string format() const;
};

/// What check() found.
struct CheckReport {
  std::vector<CheckProblem> problems;
  std::size_t tasks = 0, examples = 0;
  bool ok() const { return problems.empty(); }
};

/// Checks index files (unknown keys, bad values, missing examples), every example's files
/// (missing, unreadable, wrong type or size), and labels (grasps outside the image or off
/// their object's mask, widths out of range, masks empty). Never throws for a bad dataset;
/// `progress` shows Progress with ETA.
CheckReport check(const std::filesystem::path& dir, bool progress = false);

/// Which part of a dataset check() looks at.
struct CheckOptions {
  bool progress = false;
  std::vector<std::string> splits;     ///< only these splits (empty = every split)
  std::size_t max_tasks_per_split = 0; ///< only the first N tasks of each split (0 = all)
};
CheckReport check(const std::filesystem::path& dir, const CheckOptions& options);

/// What `eval` and `compare` call before scoring: check() over the tasks they will use, and
/// InputError naming the dataset, the number of problems and the first one if any is found
/// (a label with o1 = o2, an unknown object, a grasp outside the image, an image of the wrong
/// size, ...), since scoring such data gives plausible wrong figures. `what` names the caller.
void requireValid(const std::filesystem::path& dir, const CheckOptions& options, const std::string& what);

}  // namespace fewgrasp::dataset
