#pragma once
// Private: typed reads of YAML values that record a problem (file:line, key, value, expectation)
// in a YamlConfig instead of throwing, so `dataset check` can report every problem at once.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "fewgrasp/pipeline/yaml_config.h"

namespace fewgrasp::dataset::detail {

/// Reads map[key] as T; records "missing key" or "not a T" and returns nullopt on failure.
std::optional<long long> readInt(YamlConfig& cfg, const YAML::Node& map, const std::string& key, const std::string& path,
                                 bool required = true);
std::optional<double> readDouble(YamlConfig& cfg, const YAML::Node& map, const std::string& key, const std::string& path,
                                 bool required = true);
std::optional<std::string> readString(YamlConfig& cfg, const YAML::Node& map, const std::string& key,
                                      const std::string& path, bool required = true);
std::optional<bool> readBool(YamlConfig& cfg, const YAML::Node& map, const std::string& key, const std::string& path,
                             bool required = true);
/// A list of strings (an absent key is an empty list when not required).
std::vector<std::string> readStrings(YamlConfig& cfg, const YAML::Node& map, const std::string& key,
                                     const std::string& path, bool required = true);
/// A list of exactly n numbers.
std::optional<std::vector<double>> readNumbers(YamlConfig& cfg, const YAML::Node& map, const std::string& key,
                                               const std::string& path, std::size_t n, bool required = true);
/// map[key] must be a sequence; records a problem otherwise.
bool isList(YamlConfig& cfg, const YAML::Node& map, const std::string& key, const std::string& path, bool required = true);
/// node must be a map; records a problem otherwise.
bool isMap(YamlConfig& cfg, const YAML::Node& node, const std::string& path);

/// Fixed-precision number text, so written files are byte-identical everywhere.
std::string num(double v, int decimals);

/// map[key] as a rigid transform written as 3 rows of 4 numbers ([R | t]); records a problem
/// (and returns false) unless there are 3 rows of 4 finite numbers whose 3x3 part is a rotation.
bool readPoseRows(YamlConfig& cfg, const YAML::Node& map, const std::string& key, const std::string& path,
                  Eigen::Isometry3d& out);
/// The rows readPoseRows reads, each as "<indent>- [a, b, c, d]\n" with 6 decimals.
void writePoseRows(std::ostream& o, const Eigen::Isometry3d& pose, const std::string& indent);

}  // namespace fewgrasp::dataset::detail
