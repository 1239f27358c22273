#pragma once
// Private: the dataset files as text (writing) and back (reading, recording every problem).
// The layout and keys are documented in docs/dataset-format.md; keep the two in step.
#include <string>
#include <vector>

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
/// The four paths of an example in `folder`.
Example exampleFiles(const std::filesystem::path& folder, const std::string& split, const std::string& task,
                     const std::string& stem);

std::string labelYaml(const ExampleData& example);
/// Fills id, clutter, noise and objects (without masks). Returns false if problems were recorded.
bool readLabel(YamlConfig& cfg, ExampleData& out);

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
