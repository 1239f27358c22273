#pragma once
/// @file Reading YAML configuration against parameter schemas, collecting every problem.
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "fewgrasp/pipeline/diagnostics.h"
#include "fewgrasp/plugin/params.h"

namespace fewgrasp {

/// A parsed YAML file and the problems found in it so far.
class YamlConfig {
 public:
  /// Parses `file`; throws ValidationError (with line) on a YAML syntax error and InputError
  /// if the file cannot be read.
  static YamlConfig load(const std::filesystem::path& file);
  /// Parses text as if it came from `file` (for tests and embedded defaults).
  static YamlConfig parse(const std::string& text, const std::filesystem::path& file);

  const YAML::Node& root() const { return root_; }
  const std::filesystem::path& file() const { return file_; }
  /// Folder against which relative paths resolve.
  std::filesystem::path folder() const { return file_.parent_path(); }

  /// Records a problem at `node`'s position.
  void problem(const YAML::Node& node, const std::string& key, const std::string& message);
  /// Reports every key of map `node` not in `allowed` ("unknown key 'x'; expected one of ...").
  void checkKeys(const YAML::Node& node, const std::string& key_path,
                 const std::vector<std::string>& allowed);
  /// Validates a map of parameters against `schema`: unknown keys, wrong types, out-of-range
  /// values, missing required keys. Defaults fill what is absent; paths resolve against folder().
  /// An absent or null node means "all defaults".
  plugin::Params readParams(const plugin::ParamSchema& schema, const YAML::Node& node,
                            const std::string& key_path);
  /// Throws ValidationError if any problem was recorded.
  void throwIfProblems() const;
  const std::vector<Diagnostic>& problems() const { return problems_; }

 private:
  YamlConfig(YAML::Node root, std::filesystem::path file) : root_(std::move(root)), file_(std::move(file)) {}
  YAML::Node root_;
  std::filesystem::path file_;
  std::vector<Diagnostic> problems_;
};

}  // namespace fewgrasp
