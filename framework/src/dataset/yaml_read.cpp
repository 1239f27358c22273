#include "yaml_read.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "fewgrasp/pipeline/yaml_number.h"

namespace fewgrasp::dataset::detail {
namespace {

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

// map[key] if present and not null; else records "missing key" when required.
// (Copy-constructed, never assigned: assigning a missing key's node throws in yaml-cpp.)
std::optional<YAML::Node> present(YamlConfig& cfg, const YAML::Node& map, const std::string& key,
                                  const std::string& path, bool required, const char* expect) {
  if (!map.IsDefined() || !map.IsMap()) return std::nullopt;
  const YAML::Node n = map[key];
  if (!n.IsDefined() || n.IsNull()) {
    if (required) cfg.problem(map, join(path, key), std::string("missing key '") + key + "'; expected " + expect);
    return std::nullopt;
  }
  return n;
}

std::string shown(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

}  // namespace

std::optional<long long> readInt(YamlConfig& cfg, const YAML::Node& map, const std::string& key, const std::string& path,
                                 bool required) {
  const auto n = present(cfg, map, key, path, required, "an integer");
  if (!n) return std::nullopt;
  if (n->IsScalar()) {
    const std::string s = n->Scalar();
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (!s.empty() && !errno && *end == '\0') return v;
  }
  cfg.problem(*n, join(path, key), "value " + shown(*n) + " is not an integer; expected an integer");
  return std::nullopt;
}

std::optional<double> readDouble(YamlConfig& cfg, const YAML::Node& map, const std::string& key, const std::string& path,
                                 bool required) {
  const auto n = present(cfg, map, key, path, required, "a number");
  if (!n) return std::nullopt;
  double v;
  if (n->IsScalar() && parseNumber(n->Scalar(), v) && std::isfinite(v)) return v;
  cfg.problem(*n, join(path, key), "value " + shown(*n) + " is not a finite number; expected a finite number");
  return std::nullopt;
}

std::optional<std::string> readString(YamlConfig& cfg, const YAML::Node& map, const std::string& key,
                                      const std::string& path, bool required) {
  const auto n = present(cfg, map, key, path, required, "a string");
  if (!n) return std::nullopt;
  if (n->IsScalar()) return n->Scalar();
  cfg.problem(*n, join(path, key), "value " + shown(*n) + " is not a string; expected a string");
  return std::nullopt;
}

std::optional<bool> readBool(YamlConfig& cfg, const YAML::Node& map, const std::string& key, const std::string& path,
                             bool required) {
  const auto n = present(cfg, map, key, path, required, "true or false");
  if (!n) return std::nullopt;
  bool b;
  if (n->IsScalar() && YAML::convert<bool>::decode(*n, b)) return b;
  cfg.problem(*n, join(path, key), "value " + shown(*n) + " is not a bool; expected true or false");
  return std::nullopt;
}

std::vector<std::string> readStrings(YamlConfig& cfg, const YAML::Node& map, const std::string& key,
                                     const std::string& path, bool required) {
  std::vector<std::string> out;
  const auto n = present(cfg, map, key, path, required, "a list of strings");
  if (!n) return out;
  if (!n->IsSequence()) {
    cfg.problem(*n, join(path, key), "value " + shown(*n) + " is not a list; expected a list of strings");
    return out;
  }
  for (const auto& item : *n) {
    if (item.IsScalar()) out.push_back(item.Scalar());
    else cfg.problem(item, join(path, key), "item " + shown(item) + " is not a string; expected a string");
  }
  return out;
}

std::optional<std::vector<double>> readNumbers(YamlConfig& cfg, const YAML::Node& map, const std::string& key,
                                               const std::string& path, std::size_t count, bool required) {
  const std::string expect = "a list of " + std::to_string(count) + " numbers";
  const auto n = present(cfg, map, key, path, required, expect.c_str());
  if (!n) return std::nullopt;
  std::vector<double> out;
  if (n->IsSequence() && n->size() == count) {
    for (const auto& item : *n) {
      if (!item.IsScalar()) break;
      double v;
      if (!parseNumber(item.Scalar(), v) || !std::isfinite(v)) break;
      out.push_back(v);
    }
    if (out.size() == count) return out;
  }
  cfg.problem(*n, join(path, key), "value " + shown(*n) + " is not " + expect + "; expected " + expect);
  return std::nullopt;
}

bool isList(YamlConfig& cfg, const YAML::Node& map, const std::string& key, const std::string& path, bool required) {
  const auto n = present(cfg, map, key, path, required, "a list");
  if (!n) return false;
  if (n->IsSequence()) return true;
  cfg.problem(*n, join(path, key), "value " + shown(*n) + " is not a list; expected a list");
  return false;
}

bool isMap(YamlConfig& cfg, const YAML::Node& node, const std::string& path) {
  if (!node.IsDefined()) {
    cfg.problem(node, path, "missing; expected a map");
    return false;
  }
  if (node.IsMap()) return true;
  cfg.problem(node, path, "value " + shown(node) + " is not a map; expected a map");
  return false;
}

std::string num(double v, int decimals) {
  char buf[64];
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;  // no "-0.00"
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

bool readPoseRows(YamlConfig& cfg, const YAML::Node& map, const std::string& key, const std::string& path,
                  Eigen::Isometry3d& out) {
  if (!isList(cfg, map, key, path)) return false;
  const std::string where = join(path, key);
  const YAML::Node rows = map[key];
  if (rows.size() != 3) {
    cfg.problem(rows, where, "has " + std::to_string(rows.size()) + " rows; expected 3 rows of 4 numbers");
    return false;
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  bool ok = true;
  for (std::size_t r = 0; r < 3; ++r) {
    YAML::Node holder;
    holder["row"] = rows[r];
    if (auto v = readNumbers(cfg, holder, "row", where + "[" + std::to_string(r) + "]", 4))
      for (int c = 0; c < 4; ++c) T.matrix()(int(r), c) = (*v)[std::size_t(c)];
    else
      ok = false;
  }
  if (!ok) return false;
  // A pose whose 3x3 part is not a rotation would project every pixel to the wrong place without
  // any error downstream (written with 6 decimals, a real rotation is orthonormal to about 1e-6).
  const Eigen::Matrix3d R = T.linear();
  const double off = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(off < 1e-4) || !(R.determinant() > 0)) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "R^T R differs from identity by %.3g, det %.3g", off, R.determinant());
    cfg.problem(rows, where, std::string("rotation part is not a rotation (") + buf +
                                 "); expected an orthonormal 3x3 block with determinant +1");
    return false;
  }
  out = T;
  return true;
}

void writePoseRows(std::ostream& o, const Eigen::Isometry3d& pose, const std::string& indent) {
  const auto& T = pose.matrix();
  for (int r = 0; r < 3; ++r)
    o << indent << "- [" << num(T(r, 0), 6) << ", " << num(T(r, 1), 6) << ", " << num(T(r, 2), 6) << ", "
      << num(T(r, 3), 6) << "]\n";
}

}  // namespace fewgrasp::dataset::detail
