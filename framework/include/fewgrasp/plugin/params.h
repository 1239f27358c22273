#pragma once
/// @file Declared plugin parameters (name, type, default, constraint, doc) and their values.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace fewgrasp::plugin {

/// The type of a parameter as written in YAML.
enum class ParamType { Bool, Int, Double, String, Path, DoubleList, IntList, StringList };
/// "bool", "int", "double", "string", "path", "list of double", ...
std::string toString(ParamType type);

/// A parameter value. Paths are held as strings, already resolved against the pipeline folder.
using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>,
                                std::vector<std::int64_t>, std::vector<std::string>>;
/// YAML-like rendering of a value, for messages and `plugins show`.
std::string toString(const ParamValue& value);

/// One declared parameter. Without a default it is required.
struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Double;
  std::optional<ParamValue> default_value;
  std::optional<double> min, max;   ///< inclusive bounds on numbers (each list element too)
  std::vector<std::string> choices; ///< allowed values for strings (empty = any)
  std::string doc;                  ///< one line

  ParamSpec& range(double lo, double hi) { min = lo; max = hi; return *this; }
  ParamSpec& atLeast(double lo) { min = lo; return *this; }
  ParamSpec& oneOf(std::vector<std::string> values) { choices = std::move(values); return *this; }
  /// "double in [0, 1]", "one of {rgb, rgbd}", ... : what a valid value looks like.
  std::string expectation() const;
};

/// The parameters a plugin accepts, in declaration order.
class ParamSchema {
 public:
  ParamSpec& flag(const std::string& name, bool default_value, const std::string& doc);
  ParamSpec& integer(const std::string& name, std::optional<std::int64_t> default_value, const std::string& doc);
  ParamSpec& number(const std::string& name, std::optional<double> default_value, const std::string& doc);
  ParamSpec& text(const std::string& name, std::optional<std::string> default_value, const std::string& doc);
  /// A file or folder; relative values resolve against the pipeline file's folder.
  ParamSpec& path(const std::string& name, std::optional<std::string> default_value, const std::string& doc);
  ParamSpec& numbers(const std::string& name, std::optional<std::vector<double>> default_value, const std::string& doc);
  ParamSpec& integers(const std::string& name, std::optional<std::vector<std::int64_t>> default_value, const std::string& doc);
  ParamSpec& texts(const std::string& name, std::optional<std::vector<std::string>> default_value, const std::string& doc);

  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& name) const;
  /// Names of all parameters, comma separated, for "expected one of" messages.
  std::string names() const;

 private:
  ParamSpec& add(ParamSpec spec);
  std::vector<ParamSpec> specs_;
};

/// Validated parameter values, every declared parameter present (defaults filled in).
class Params {
 public:
  Params() = default;
  explicit Params(std::vector<std::pair<std::string, ParamValue>> values) : values_(std::move(values)) {}

  bool has(const std::string& name) const;
  /// Typed access; throws UsageError if the name is unknown or the type differs.
  /// Int parameters may be read as double.
  template <typename T> T get(const std::string& name) const;
  /// A Path parameter as a filesystem path.
  std::filesystem::path path(const std::string& name) const;
  const std::vector<std::pair<std::string, ParamValue>>& values() const { return values_; }
  void set(const std::string& name, ParamValue value);

  /// Every default of a schema, throwing UsageError if any parameter is required:
  /// for code (tests, benchmarks) that builds a plugin without a pipeline file.
  static Params defaults(const ParamSchema& schema);

 private:
  const ParamValue& lookup(const std::string& name) const;
  std::vector<std::pair<std::string, ParamValue>> values_;
};

template <> bool Params::get<bool>(const std::string&) const;
template <> std::int64_t Params::get<std::int64_t>(const std::string&) const;
template <> int Params::get<int>(const std::string&) const;
template <> double Params::get<double>(const std::string&) const;
template <> std::string Params::get<std::string>(const std::string&) const;
template <> std::vector<double> Params::get<std::vector<double>>(const std::string&) const;
template <> std::vector<std::int64_t> Params::get<std::vector<std::int64_t>>(const std::string&) const;
template <> std::vector<std::string> Params::get<std::vector<std::string>>(const std::string&) const;

}  // namespace fewgrasp::plugin
