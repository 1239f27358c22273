#include "plugin_params.h"

#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "fewgrasp/pipeline/diagnostics.h"
#include "fewgrasp/pipeline/yaml_config.h"

namespace fewgrasp::python {
namespace {

// One Python value as the YAML scalar or sequence a pipeline file would hold, so that the
// pipeline's validation (and its messages) apply unchanged.
YAML::Node toYaml(const py::handle& value, const std::string& name) {
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>());
  if (py::isinstance<py::int_>(value)) return YAML::Node(value.cast<long long>());
  if (py::isinstance<py::float_>(value)) {
    // yaml-cpp writes a double with full precision; non-finite values are refused by the schema.
    return YAML::Node(value.cast<double>());
  }
  if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
  const py::module_ os = py::module_::import("os");
  if (py::isinstance(value, os.attr("PathLike"))) return YAML::Node(py::str(os.attr("fspath")(value)).cast<std::string>());
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const py::handle& item : value) seq.push_back(toYaml(item, name));
    return seq;
  }
  throw py::type_error(name + ": a " + py::str(value.get_type().attr("__name__")).cast<std::string>() +
                       " cannot be a plugin parameter; expected bool, int, float, str, a path or a list of them");
}

}  // namespace

plugin::Params paramsFromKwargs(const plugin::ParamSchema& schema, const py::dict& kwargs, const std::string& what) {
  YAML::Node params(YAML::NodeType::Map);
  for (const auto& [key, value] : kwargs) {
    const std::string name = py::str(key).cast<std::string>();
    params[name] = toYaml(value, name);
  }
  // Relative paths resolve against the folder of the "file", here the working folder.
  YamlConfig cfg = YamlConfig::parse("{}", std::filesystem::current_path() / "<python>");
  const plugin::Params out = cfg.readParams(schema, params, "");
  if (!cfg.problems().empty()) {
    std::vector<Diagnostic> problems = cfg.problems();
    for (Diagnostic& d : problems) {
      // Python arguments have no file or line: name the plugin instead.
      d.file = what;
      d.line = d.column = 0;
      if (!d.key.empty() && d.key.front() == '.') d.key.erase(0, 1);
    }
    throw ValidationError(problems);
  }
  return out;
}

}  // namespace fewgrasp::python
