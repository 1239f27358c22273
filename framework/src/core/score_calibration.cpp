#include "fewgrasp/core/score_calibration.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"

namespace fewgrasp {

namespace {
double logit(double s) {
  const double c = std::clamp(s, 1e-6, 1 - 1e-6);
  return std::log(c / (1 - c));
}
}  // namespace

double ScoreCalibration::apply(double s) const {
  if (method == Method::Platt) return 1.0 / (1.0 + std::exp(-(a * logit(s) + b)));
  if (knot_scores.empty()) return s;
  if (s <= knot_scores.front()) return knot_probabilities.front();
  if (s >= knot_scores.back()) return knot_probabilities.back();
  const auto hi = std::upper_bound(knot_scores.begin(), knot_scores.end(), s);
  const std::size_t j = std::size_t(hi - knot_scores.begin()), i = j - 1;
  const double t = (s - knot_scores[i]) / std::max(1e-12, knot_scores[j] - knot_scores[i]);
  return knot_probabilities[i] + t * (knot_probabilities[j] - knot_probabilities[i]);
}

std::filesystem::path calibrationSidecarOf(const std::filesystem::path& checkpoint) {
  std::filesystem::path p = checkpoint;
  p.replace_extension(".calibration.yaml");
  return p;
}

void writeCalibration(const std::filesystem::path& path, const ScoreCalibration& c) {
  YAML::Emitter e;
  e << YAML::Comment("Confidence calibration of the checkpoint beside it; fitted on held-out training examples.");
  e << YAML::BeginMap;
  e << YAML::Key << "command" << YAML::Value << c.command;
  e << YAML::Key << "examples" << YAML::Value << c.examples;
  e << YAML::Key << "ece_before" << YAML::Value << c.ece_before;
  e << YAML::Key << "ece_after" << YAML::Value << c.ece_after;
  e << YAML::Key << "method" << YAML::Value << (c.method == ScoreCalibration::Method::Platt ? "platt" : "isotonic");
  if (c.method == ScoreCalibration::Method::Platt) {
    e << YAML::Key << "a" << YAML::Value << c.a << YAML::Key << "b" << YAML::Value << c.b;
  } else {
    e << YAML::Key << "scores" << YAML::Value << YAML::Flow << c.knot_scores;
    e << YAML::Key << "probabilities" << YAML::Value << YAML::Flow << c.knot_probabilities;
  }
  e << YAML::EndMap;
  writeTextAtomically(path, std::string(e.c_str()) + "\n");
}

ScoreCalibration readCalibration(const std::filesystem::path& path) {
  YAML::Node root;
  try {
    root = YAML::Load(readTextFile(path));
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}: not YAML: {}", path.string(), e.mark.line + 1, e.msg));
  }
  const auto fail = [&](const YAML::Node& n, const std::string& key, const std::string& what) {
    const int line = n && n.Mark().line >= 0 ? n.Mark().line + 1 : 1;
    std::string value = n && n.IsScalar() ? n.Scalar() : std::string(n ? "(not a scalar)" : "(missing)");
    throw InputError(fmt::format("{}:{}: {} = '{}'; expected {}", path.string(), line, key, value, what));
  };
  if (!root.IsMap()) fail(root, "(file)", "a YAML map with method and its parameters");
  const auto number = [&](const char* key) {
    const YAML::Node n = root[key];
    double v = 0;
    try {
      if (!n || !n.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, key, "a number");
    }
    if (!std::isfinite(v)) fail(n, key, "a finite number");
    return v;
  };
  ScoreCalibration c;
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    if (k != "command" && k != "examples" && k != "ece_before" && k != "ece_after" && k != "method" && k != "a" &&
        k != "b" && k != "scores" && k != "probabilities")
      fail(kv.first, k, "one of command, examples, ece_before, ece_after, method, a, b, scores, probabilities (unknown key)");
  }
  if (root["command"]) c.command = root["command"].as<std::string>();
  if (root["examples"]) c.examples = std::size_t(number("examples"));
  if (root["ece_before"]) c.ece_before = number("ece_before");
  if (root["ece_after"]) c.ece_after = number("ece_after");
  const YAML::Node m = root["method"];
  const std::string method = m && m.IsScalar() ? m.Scalar() : "";
  if (method == "platt") {
    c.method = ScoreCalibration::Method::Platt;
    c.a = number("a");
    c.b = number("b");
    if (!(c.a > 0)) fail(root["a"], "a", "a positive slope (the map must keep the scores' order)");
  } else if (method == "isotonic") {
    c.method = ScoreCalibration::Method::Isotonic;
    const auto list = [&](const char* key) {
      const YAML::Node n = root[key];
      if (!n || !n.IsSequence() || n.size() == 0) fail(n, key, "a non-empty list of numbers in [0, 1]");
      std::vector<double> v;
      for (const auto& x : n) {
        double d = -1;
        try { d = x.as<double>(); } catch (const YAML::Exception&) { fail(x, key, "numbers in [0, 1]"); }
        if (!(d >= 0 && d <= 1)) fail(x, key, "numbers in [0, 1]");
        v.push_back(d);
      }
      return v;
    };
    c.knot_scores = list("scores");
    c.knot_probabilities = list("probabilities");
    if (c.knot_scores.size() != c.knot_probabilities.size())
      fail(root["probabilities"], "probabilities", fmt::format("as many values as scores ({})", c.knot_scores.size()));
    for (std::size_t i = 1; i < c.knot_scores.size(); ++i) {
      if (!(c.knot_scores[i] > c.knot_scores[i - 1])) fail(root["scores"], "scores", "strictly increasing values");
      if (c.knot_probabilities[i] < c.knot_probabilities[i - 1])
        fail(root["probabilities"], "probabilities", "non-decreasing values");
    }
  } else {
    fail(m, "method", "platt or isotonic");
  }
  return c;
}

std::optional<ScoreCalibration> loadCalibrationSidecar(const std::filesystem::path& checkpoint) {
  if (checkpoint.empty()) return std::nullopt;
  const auto p = calibrationSidecarOf(checkpoint);
  if (!std::filesystem::exists(p)) return std::nullopt;
  return readCalibration(p);
}

}  // namespace fewgrasp
