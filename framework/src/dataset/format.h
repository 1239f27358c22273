#pragma once
// Private: the dataset files as text (writing) and back (reading, recording every problem).
// The layout and keys are documented in docs/dataset-format.md; keep the two in step.
#include <string>
#include <vector>

#include "fewgrasp/dataset/check.h"
#include "fewgrasp/dataset/dataset.h"
#include "fewgrasp/pipeline/yaml_config.h"
#include "fewgrasp/world/catalogue.h"

namespace fewgrasp::dataset::detail {

inline constexpr const char* kDatasetFile = "dataset.yaml";
inline constexpr const char* kObjectsFile = "objects.yaml";
inline constexpr const char* kTaskFile = "task.yaml";
inline constexpr const char* kGenerationFile = "generation.yaml";
inline constexpr double kDepthUnitM = 0.001;  // depth PNG: 1 unit = 1 mm

/// Example file names from a stem.
std::string rgbName(const std::string& stem);
std::string depthName(const std::string& stem);
std::string instancesName(const std::string& stem);
std::string labelName(const std::string& stem);
std::string goodGraspsName(const std::string& stem);
/// The paths of an example in `folder` (the good-grasp file may not exist).
Example exampleFiles(const std::filesystem::path& folder, const std::string& split, const std::string& task,
                     const std::string& stem);

std::string labelYaml(const ExampleData& example);
/// Fills id, clutter, noise and objects (without masks and good grasps). Returns false if
/// problems were recorded.
bool readLabel(YamlConfig& cfg, ExampleData& out);

/// Every object's good grasps as CSV, one row each; empty if no object has any (then the
/// file is not written). They are not in the label YAML because yaml-cpp takes about 30 ms
/// for a label with hundreds of them, which halved the speed of meta-training.
std::string goodGraspsCsv(const ExampleData& example);
/// Reads the good-grasp file `file` and appends its rows to the good_grasps of the objects of
/// `out`, which readLabel has filled (with no good grasps); rows name their object by id.
/// Returns every problem (file, line, message). With `lines`, (*lines)[i][k] is the file line
/// of good grasp k of object i.
std::vector<CheckProblem> readGoodGrasps(const std::filesystem::path& file, ExampleData& out,
                                         std::vector<std::vector<int>>* lines = nullptr);

std::string taskYaml(const Task& task, const std::vector<std::string>& support, const std::vector<std::string>& query,
                     const std::vector<std::string>& training, const std::vector<std::string>& held_out);
/// Reads task.yaml in `folder` (split given); fills the Example lists with paths.
bool readTask(YamlConfig& cfg, const std::filesystem::path& folder, const std::string& split, Task& out);

struct SplitCount {
  std::string name;
  std::size_t tasks = 0, examples = 0;
};
std::string datasetYaml(const DatasetInfo& info, const std::vector<SplitCount>& splits);
bool readDatasetInfo(YamlConfig& cfg, DatasetInfo& out, std::vector<SplitCount>& splits);

std::string objectsYaml(const world::Catalogue& catalogue);
bool readObjects(YamlConfig& cfg, std::vector<ObjectInfo>& out);

}  // namespace fewgrasp::dataset::detail
