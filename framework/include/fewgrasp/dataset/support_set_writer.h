#pragma once
/// @file Writing demonstrations (a person's support set) as a one-task dataset folder.
///
/// The folder is a complete dataset in the documented format (docs/dataset-format.md): its
/// dataset.yaml, objects.yaml, one split with one task whose `support` lists the demonstrated
/// examples, and each example's four files written by writeExample(). `fewgrasp dataset check`
/// reads it like any other dataset, and `Task::supportSet` loads it for a policy to adapt on.
#include <filesystem>
#include <string>
#include <vector>

#include "fewgrasp/dataset/dataset.h"

namespace fewgrasp::dataset {

/// A support set to write. Ids (name, task, stems, object ids, families, parts) must be plain
/// identifiers (letters, digits, `_`, `-`, `.`), since they become file names and YAML scalars.
struct SupportDatasetSpec {
  std::string name;                  ///< dataset name (dataset.yaml `name`)
  std::string generator = "fewgrasp serve (demonstrations)";
  std::string split = "test1";       ///< a split name of kSplits; its pool is given to every object
  std::string task_id = "task_000";
  CameraModel camera;
  /// Every object named by the examples' labels (id, family; pool is set from the split).
  std::vector<ObjectInfo> objects;
  /// Point index of o1 and o2 (task.yaml targets[].point and the target grasps' `point`).
  std::array<int, 2> target_points{0, 0};
  Clutter clutter = Clutter::NonCluttered;
  /// The demonstrated examples, in order; each holds o1 (branch 0) and o2 (branch 1) with
  /// target_grasps and masks. Their `id` is the stem they are written as.
  std::vector<ExampleData> support;
};

/// The pool whose objects a split may show ("train", "test", "unseen_validation", "unseen_test");
/// throws UsageError for an unknown split.
std::string poolOfSplit(const std::string& split);

/// True if `id` is non-empty, at most 64 characters, and only letters, digits, `_`, `-`, `.`
/// (not starting with `.`).
bool isPlainIdentifier(const std::string& id);

/// Writes `spec` into `out` (which must be absent or empty, else InputError), staged under a
/// temporary name and renamed into place when complete, so a failure leaves nothing at `out`.
/// Throws InputError naming the field and value for a bad spec (an id that is not plain, an
/// example without o1 or o2, o1 = o2, an object not in `objects`).
void writeSupportDataset(const SupportDatasetSpec& spec, const std::filesystem::path& out);

}  // namespace fewgrasp::dataset
