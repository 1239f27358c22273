#include "fewgrasp/plugin/params.h"
#include "fewgrasp/plugin/number_check.h"

#include <cmath>
#include <sstream>

#include "fewgrasp/core/error.h"

namespace fewgrasp::plugin {

std::string toString(ParamType t) {
  switch (t) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "int";
    case ParamType::Double: return "double";
    case ParamType::String: return "string";
    case ParamType::Path: return "path";
    case ParamType::DoubleList: return "list of double";
    case ParamType::IntList: return "list of int";
    case ParamType::StringList: return "list of string";
  }
  return "?";
}

namespace {
std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
template <typename T>
std::string list(const std::vector<T>& v) {
  std::ostringstream s;
  s << "[";
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  s << "]";
  return s.str();
}
}  // namespace

std::string toString(const ParamValue& v) {
  struct V {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return num(d); }
    std::string operator()(const std::string& s) const { return "\"" + s + "\""; }
    std::string operator()(const std::vector<double>& l) const { return list(l); }
    std::string operator()(const std::vector<std::int64_t>& l) const { return list(l); }
    std::string operator()(const std::vector<std::string>& l) const { return list(l); }
  };
  return std::visit(V{}, v);
}

std::string ParamSpec::expectation() const {
  std::ostringstream s;
  s << toString(type);
  if (min && max) s << " in [" << num(*min) << ", " << num(*max) << "]";
  else if (min) s << " >= " << num(*min);
  else if (max) s << " <= " << num(*max);
  if (!choices.empty()) {
    s << " one of {";
    for (std::size_t i = 0; i < choices.size(); ++i) s << (i ? ", " : "") << choices[i];
    s << "}";
  }
  return s.str();
}

std::string numberProblem(const ParamSpec& spec, double x) {
  if (!std::isfinite(x)) return "is not a finite number";
  if ((spec.min && x < *spec.min) || (spec.max && x > *spec.max)) return "is out of range";
  return {};
}

ParamSpec& ParamSchema::add(ParamSpec spec) {
  for (const auto& s : specs_)
    if (s.name == spec.name) throw UsageError("parameter '" + spec.name + "' declared twice");
  specs_.push_back(std::move(spec));
  return specs_.back();
}

#define FEWGRASP_SCHEMA_ADD(method, Type, CppType)                                              \
  ParamSpec& ParamSchema::method(const std::string& name, std::optional<CppType> def,           \
                                 const std::string& doc) {                                      \
    ParamSpec s;                                                                                \
    s.name = name;                                                                              \
    s.type = ParamType::Type;                                                                   \
    if (def) s.default_value = ParamValue(*def);                                                \
    s.doc = doc;                                                                                \
    return add(std::move(s));                                                                   \
  }
FEWGRASP_SCHEMA_ADD(integer, Int, std::int64_t)
FEWGRASP_SCHEMA_ADD(number, Double, double)
FEWGRASP_SCHEMA_ADD(text, String, std::string)
FEWGRASP_SCHEMA_ADD(path, Path, std::string)
FEWGRASP_SCHEMA_ADD(numbers, DoubleList, std::vector<double>)
FEWGRASP_SCHEMA_ADD(integers, IntList, std::vector<std::int64_t>)
FEWGRASP_SCHEMA_ADD(texts, StringList, std::vector<std::string>)
#undef FEWGRASP_SCHEMA_ADD

ParamSpec& ParamSchema::flag(const std::string& name, bool def, const std::string& doc) {
  ParamSpec s;
  s.name = name;
  s.type = ParamType::Bool;
  s.default_value = ParamValue(def);
  s.doc = doc;
  return add(std::move(s));
}

const ParamSpec* ParamSchema::find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

std::string ParamSchema::names() const {
  std::string out;
  for (const auto& s : specs_) out += (out.empty() ? "" : ", ") + s.name;
  return out.empty() ? "(none)" : out;
}

bool Params::has(const std::string& name) const {
  for (const auto& [k, v] : values_)
    if (k == name) return true;
  return false;
}

const ParamValue& Params::lookup(const std::string& name) const {
  for (const auto& [k, v] : values_)
    if (k == name) return v;
  throw UsageError("parameter '" + name + "' is not declared by this plugin");
}

void Params::set(const std::string& name, ParamValue value) {
  for (auto& [k, v] : values_)
    if (k == name) { v = std::move(value); return; }
  values_.emplace_back(name, std::move(value));
}

namespace {
template <typename T>
const T& as(const ParamValue& v, const std::string& name, const char* type) {
  if (const T* p = std::get_if<T>(&v)) return *p;
  throw UsageError("parameter '" + name + "' is not of type " + type);
}
}  // namespace

template <> bool Params::get<bool>(const std::string& n) const { return as<bool>(lookup(n), n, "bool"); }
template <> std::int64_t Params::get<std::int64_t>(const std::string& n) const {
  return as<std::int64_t>(lookup(n), n, "int");
}
template <> int Params::get<int>(const std::string& n) const { return int(get<std::int64_t>(n)); }
template <> double Params::get<double>(const std::string& n) const {
  const ParamValue& v = lookup(n);
  if (const auto* i = std::get_if<std::int64_t>(&v)) return double(*i);
  return as<double>(v, n, "double");
}
template <> std::string Params::get<std::string>(const std::string& n) const {
  return as<std::string>(lookup(n), n, "string");
}
template <> std::vector<double> Params::get<std::vector<double>>(const std::string& n) const {
  return as<std::vector<double>>(lookup(n), n, "list of double");
}
template <> std::vector<std::int64_t> Params::get<std::vector<std::int64_t>>(const std::string& n) const {
  return as<std::vector<std::int64_t>>(lookup(n), n, "list of int");
}
template <> std::vector<std::string> Params::get<std::vector<std::string>>(const std::string& n) const {
  return as<std::vector<std::string>>(lookup(n), n, "list of string");
}

std::filesystem::path Params::path(const std::string& name) const { return get<std::string>(name); }

Params Params::defaults(const ParamSchema& schema) {
  Params p;
  for (const auto& s : schema.specs()) {
    if (!s.default_value) throw UsageError("parameter '" + s.name + "' is required and has no default");
    p.set(s.name, *s.default_value);
  }
  return p;
}

}  // namespace fewgrasp::plugin
