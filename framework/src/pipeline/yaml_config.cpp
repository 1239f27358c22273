#include "fewgrasp/pipeline/yaml_config.h"

#include <cerrno>
#include <cstdlib>
#include <sstream>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/pipeline/yaml_number.h"
#include "fewgrasp/plugin/number_check.h"
#include "strict_yaml.h"
#include "fewgrasp/core/input_file.h"

namespace fs = std::filesystem;
using fewgrasp::plugin::ParamSpec;
using fewgrasp::plugin::ParamType;
using fewgrasp::plugin::ParamValue;

namespace fewgrasp {

namespace {

bool parseInt(const std::string& s, std::int64_t& out) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (errno || *end != '\0') return false;
  out = v;
  return true;
}


bool parseBool(const YAML::Node& n, bool& out) {
  return YAML::convert<bool>::decode(n, out);
}

/// yaml-cpp keeps an alias as a second reference to one node, so a few lines of aliases can
/// stand for billions of nodes to anything that walks the tree ("billion laughs"), and deep
/// nesting makes every recursive walk deep. Both are refused before anything walks the
/// document; the walk here is iterative and stops at the budget.
void checkYamlShape(const YAML::Node& root, const fs::path& file) {
  struct Item {
    YAML::Node node;
    int depth;
  };
  std::vector<Item> stack{{root, 1}};
  std::size_t visited = 0;
  auto refuse = [&](const YAML::Node& at, const std::string& message) {
    Diagnostic d;
    d.file = file;
    const YAML::Mark m = at.Mark();
    d.line = m.is_null() ? 0 : m.line + 1;
    d.column = m.is_null() ? 0 : m.column + 1;
    d.message = message;
    throw ValidationError({d});
  };
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    if (++visited > kMaxYamlNodes)
      refuse(item.node, "YAML document expands to more than " + std::to_string(kMaxYamlNodes) +
                            " nodes (an alias counts each time it is used); expected a smaller document");
    if (item.depth > kMaxYamlDepth)
      refuse(item.node, "YAML nested deeper than " + std::to_string(kMaxYamlDepth) + " levels; expected a flatter document");
    if (item.node.IsSequence()) {
      for (const YAML::Node& child : item.node) stack.push_back({child, item.depth + 1});
    } else if (item.node.IsMap()) {
      for (const auto& kv : item.node) {
        stack.push_back({kv.first, item.depth + 1});
        stack.push_back({kv.second, item.depth + 1});
      }
    }
  }
}

std::string show(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

}  // namespace

bool parseNumber(const std::string& s, double& out) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (errno || *end != '\0') return false;
  out = v;
  return true;
}

YamlConfig YamlConfig::parse(const std::string& text, const fs::path& file) {
  if (text.size() > kMaxYamlFileBytes) {
    Diagnostic d;
    d.file = file;
    d.message = "YAML document of " + std::to_string(text.size()) + " bytes; expected at most " +
                std::to_string(kMaxYamlFileBytes >> 20) + " MiB";
    throw ValidationError({d});
  }
  try {
    YAML::Node root = YAML::Load(text);
    checkYamlShape(root, file);
    if (auto problems = strictnessProblems(text, file); !problems.empty()) throw ValidationError(std::move(problems));
    return YamlConfig(std::move(root), file);
  } catch (const YAML::Exception& e) {
    Diagnostic d;
    d.file = file;
    d.line = e.mark.is_null() ? 0 : e.mark.line + 1;
    d.column = e.mark.is_null() ? 0 : e.mark.column + 1;
    d.message = "YAML syntax error: " + e.msg;
    throw ValidationError({d});
  }
}

YamlConfig YamlConfig::load(const fs::path& file) {
  // Bounded before reading: a FIFO or a 50 MB file is refused at once (core/input_file.h).
  return parse(readBoundedFile(file, kMaxYamlFileBytes), fs::absolute(file));
}

void YamlConfig::problem(const YAML::Node& node, const std::string& key, const std::string& message) {
  Diagnostic d;
  d.file = file_;
  const YAML::Mark m = node.IsDefined() ? node.Mark() : YAML::Mark::null_mark();
  d.line = m.is_null() ? 0 : m.line + 1;
  d.column = m.is_null() ? 0 : m.column + 1;
  d.key = key;
  d.message = message;
  problems_.push_back(std::move(d));
}

void YamlConfig::checkKeys(const YAML::Node& node, const std::string& key_path,
                           const std::vector<std::string>& allowed) {
  if (!node.IsMap()) return;
  std::string expected;
  for (const auto& a : allowed) expected += (expected.empty() ? "" : ", ") + a;
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == key;
    if (!ok)
      problem(kv.first, key_path.empty() ? key : key_path + "." + key,
              "unknown key '" + key + "'; expected one of: " + expected);
  }
}

plugin::Params YamlConfig::readParams(const plugin::ParamSchema& schema, const YAML::Node& node,
                                      const std::string& key_path) {
  plugin::Params params;
  const bool present = node.IsDefined() && !node.IsNull();
  if (present && !node.IsMap()) {
    problem(node, key_path, "expected a map of parameters, got " + show(node));
    return params;
  }
  if (present) {
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      if (!schema.find(key))
        problem(kv.first, key_path + "." + key,
                "unknown parameter '" + key + "'; expected one of: " + schema.names());
    }
  }
  for (const ParamSpec& spec : schema.specs()) {
    const std::string key = key_path + "." + spec.name;
    const YAML::Node v = present ? node[spec.name] : YAML::Node();
    if (!v.IsDefined() || v.IsNull()) {
      if (spec.default_value) params.set(spec.name, *spec.default_value);
      else problem(present ? node : root_, key, "missing required parameter '" + spec.name +
                                                    "'; expected " + spec.expectation() + " (" + spec.doc + ")");
      continue;
    }
    auto bad = [&](const YAML::Node& at, const std::string& what) {
      problem(at, key, "value " + show(at) + " " + what + "; expected " + spec.expectation());
    };
    auto inRange = [&](const YAML::Node& at, double x) {
      const std::string why = plugin::numberProblem(spec, x);
      if (!why.empty()) bad(at, why);
      return why.empty();
    };
    auto scalarInt = [&](const YAML::Node& at, std::int64_t& out) {
      if (!at.IsScalar() || !parseInt(at.Scalar(), out)) { bad(at, "is not an integer"); return false; }
      return inRange(at, double(out));
    };
    auto scalarDouble = [&](const YAML::Node& at, double& out) {
      if (!at.IsScalar() || !parseNumber(at.Scalar(), out)) { bad(at, "is not a number"); return false; }
      return inRange(at, out);
    };
    auto scalarString = [&](const YAML::Node& at, std::string& out) {
      if (!at.IsScalar()) { bad(at, "is not a string"); return false; }
      out = at.Scalar();
      if (!spec.choices.empty()) {
        bool ok = false;
        for (const auto& c : spec.choices) ok = ok || c == out;
        if (!ok) { bad(at, "is not allowed"); return false; }
      }
      return true;
    };
    switch (spec.type) {
      case ParamType::Bool: {
        bool b;
        if (!v.IsScalar() || !parseBool(v, b)) bad(v, "is not a bool");
        else params.set(spec.name, b);
        break;
      }
      case ParamType::Int: {
        std::int64_t i;
        if (scalarInt(v, i)) params.set(spec.name, i);
        break;
      }
      case ParamType::Double: {
        double d;
        if (scalarDouble(v, d)) params.set(spec.name, d);
        break;
      }
      case ParamType::String: {
        std::string s;
        if (scalarString(v, s)) params.set(spec.name, s);
        break;
      }
      case ParamType::Path: {
        std::string s;
        if (scalarString(v, s)) {
          fs::path p(s);
          if (p.is_relative()) p = folder() / p;
          params.set(spec.name, p.lexically_normal().string());
        }
        break;
      }
      case ParamType::DoubleList:
      case ParamType::IntList:
      case ParamType::StringList: {
        if (!v.IsSequence()) { bad(v, "is not a list"); break; }
        bool ok = true;
        std::vector<double> ds;
        std::vector<std::int64_t> is;
        std::vector<std::string> ss;
        for (const auto& item : v) {
          if (spec.type == ParamType::DoubleList) { double d; ok = scalarDouble(item, d) && ok; ds.push_back(d); }
          else if (spec.type == ParamType::IntList) { std::int64_t i; ok = scalarInt(item, i) && ok; is.push_back(i); }
          else { std::string s; ok = scalarString(item, s) && ok; ss.push_back(s); }
        }
        if (!ok) break;
        if (spec.type == ParamType::DoubleList) params.set(spec.name, ds);
        else if (spec.type == ParamType::IntList) params.set(spec.name, is);
        else params.set(spec.name, ss);
        break;
      }
    }
  }
  return params;
}

void YamlConfig::throwIfProblems() const {
  if (!problems_.empty()) throw ValidationError(problems_);
}

}  // namespace fewgrasp
