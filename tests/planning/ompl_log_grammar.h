#pragma once
/// @file A checker of OMPL's benchmark log grammar, as `ompl_benchmark_statistics.py` (OMPL
/// 1.5.2, scripts/) reads it into SQLite, for tests on machines without that script.
///
/// It follows the script's readBenchmarkLog line by line and is stricter where the script
/// would fail later in SQLite: every `name TYPE` must end in an SQLite column type and the
/// name must be a plain identifier (the script splices both into ALTER TABLE), every run line
/// must hold one value per property, each parseable as its type.
#include <algorithm>
#include <cstdlib>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fewgrasp::test {

struct OmplLogSummary {
  std::string problem;  ///< empty: the log parses
  std::string version;  ///< what the script stores as the version ("OMPL 1.5.2")
  std::vector<std::string> experiment_columns;
  std::vector<std::string> run_columns;
  std::size_t planners = 0, runs = 0;
};

inline OmplLogSummary parseOmplBenchmarkLog(const std::string& text) {
  OmplLogSummary s;
  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  std::size_t i = 0;
  auto fail = [&](const std::string& why) {
    s.problem = "line " + std::to_string(i + 1) + ": " + why + (i < lines.size() ? " (got '" + lines[i] + "')" : " (at the end)");
    return s;
  };
  auto tokens = [](const std::string& l) {
    std::istringstream in(l);
    std::vector<std::string> t;
    for (std::string w; in >> w;) t.push_back(w);
    return t;
  };
  auto endsWith = [&](const std::vector<std::string>& t, const std::vector<std::string>& tail) {
    if (t.size() < tail.size() + 1) return false;
    for (std::size_t k = 0; k < tail.size(); ++k)
      if (t[t.size() - tail.size() + k] != tail[k]) return false;
    return true;
  };
  auto isInt = [](const std::string& v) { return std::regex_match(v, std::regex("-?[0-9]+")); };
  auto isReal = [](const std::string& v) {
    if (v.empty() || v == "nan" || v == "inf" || v == "-inf") return true;
    char* end = nullptr;
    std::strtod(v.c_str(), &end);
    return end && *end == '\0';
  };
  const std::regex identifier("[A-Za-z_][A-Za-z0-9_]*");
  const std::regex sql_type("(INTEGER|REAL|BOOLEAN|TEXT|ENUM|DATETIME|VARCHAR\\([0-9]+\\))");
  auto multiline = [&](bool required) {
    if (i >= lines.size() || lines[i].rfind("<<<|", 0) != 0) return !required;
    for (++i; i < lines.size(); ++i)
      if (lines[i].rfind("|>>>", 0) == 0) { ++i; return true; }
    return false;
  };

  s.version = "OMPL 0.0.0";
  if (i < lines.size() && tokens(lines[i]).size() >= 2 && tokens(lines[i])[1] == "version") {
    s.version = tokens(lines[i])[0] + " " + tokens(lines[i]).back();
    ++i;
  }
  if (i >= lines.size() || tokens(lines[i]).empty() || tokens(lines[i])[0] != "Experiment") return fail("expected 'Experiment NAME'");
  ++i;
  if (i < lines.size() && endsWith(tokens(lines[i]), {"experiment", "properties"})) {
    const int n = std::atoi(tokens(lines[i])[0].c_str());
    ++i;
    for (int k = 0; k < n; ++k, ++i) {
      if (i >= lines.size()) return fail("missing experiment property");
      const auto eq = lines[i].find(" = ");
      if (eq == std::string::npos) return fail("experiment property without ' = '");
      const auto nt = tokens(lines[i].substr(0, eq));
      if (nt.size() < 2) return fail("experiment property without a type ('name TYPE = value')");
      std::string name;
      for (std::size_t w = 0; w + 1 < nt.size(); ++w) name += nt[w];
      if (!std::regex_match(name, identifier)) return fail("experiment property name is not an SQL identifier");
      if (!std::regex_match(nt.back(), sql_type)) return fail("experiment property type is not an SQLite type");
      s.experiment_columns.push_back(name);
    }
  }
  if (i >= lines.size() || lines[i].rfind("Running on ", 0) != 0) return fail("expected 'Running on HOST'");
  ++i;
  if (i >= lines.size() || lines[i].rfind("Starting", 0) != 0) return fail("expected 'Starting at DATE'");
  ++i;
  if (!multiline(true)) return fail("expected the setup block <<<| ... |>>>");
  if (!multiline(false)) return fail("unterminated CPU info block");
  auto numbered = [&](const std::vector<std::string>& tail, bool real) {
    if (i >= lines.size()) return false;
    const auto t = tokens(lines[i]);
    if (!endsWith(t, tail) || !(real ? isReal(t[0]) : isInt(t[0]))) return false;
    ++i;
    return true;
  };
  if (!numbered({"is", "the", "random", "seed"}, false)) return fail("expected 'SEED is the random seed'");
  if (!numbered({"seconds", "per", "run"}, true)) return fail("expected 'T seconds per run'");
  if (!numbered({"MB", "per", "run"}, true)) return fail("expected 'M MB per run'");
  numbered({"runs", "per", "planner"}, false);
  if (!numbered({"seconds", "spent", "to", "collect", "the", "data"}, true)) return fail("expected the total time");
  std::size_t enum_values = 0;
  if (i < lines.size() && tokens(lines[i]).size() >= 2 && tokens(lines[i])[tokens(lines[i]).size() - 2] == "enum") {
    const int n = std::atoi(tokens(lines[i])[0].c_str());
    ++i;
    for (int k = 0; k < n; ++k, ++i) {
      if (i >= lines.size() || lines[i].find('|') == std::string::npos) return fail("expected 'name|value|...'");
      enum_values = std::size_t(std::count(lines[i].begin(), lines[i].end(), '|'));
    }
  }
  if (i >= lines.size() || !endsWith(tokens(lines[i]), {"planners"})) return fail("expected 'N planners'");
  s.planners = std::size_t(std::atoi(tokens(lines[i])[0].c_str()));
  ++i;
  for (std::size_t p = 0; p < s.planners; ++p) {
    if (i >= lines.size() || lines[i].empty()) return fail("expected a planner name");
    ++i;
    if (i >= lines.size() || !endsWith(tokens(lines[i]), {"common", "properties"})) return fail("expected 'N common properties'");
    const int common = std::atoi(tokens(lines[i])[0].c_str());
    i += std::size_t(common) + 1;
    if (i >= lines.size() || !endsWith(tokens(lines[i]), {"properties", "for", "each", "run"}))
      return fail("expected 'N properties for each run'");
    const int nprops = std::atoi(tokens(lines[i])[0].c_str());
    ++i;
    std::vector<std::string> types;
    for (int k = 0; k < nprops; ++k, ++i) {
      const auto t = i < lines.size() ? tokens(lines[i]) : std::vector<std::string>{};
      if (t.size() < 2) return fail("run property without a type ('name TYPE')");
      std::string name = t[0];
      for (std::size_t w = 1; w + 1 < t.size(); ++w) name += "_" + t[w];
      if (!std::regex_match(name, identifier)) return fail("run property name is not an SQL identifier");
      if (!std::regex_match(t.back(), sql_type)) return fail("run property type is not an SQLite type");
      types.push_back(t.back());
      s.run_columns.push_back(name);
    }
    if (i >= lines.size() || !endsWith(tokens(lines[i]), {"runs"})) return fail("expected 'N runs'");
    const int nruns = std::atoi(tokens(lines[i])[0].c_str());
    ++i;
    for (int r = 0; r < nruns; ++r, ++i) {
      if (i >= lines.size()) return fail("missing run line");
      std::vector<std::string> values;
      std::string rest = lines[i];
      for (std::size_t at; (at = rest.find("; ")) != std::string::npos; rest = rest.substr(at + 2))
        values.push_back(rest.substr(0, at));
      if (values.size() != types.size()) return fail("run line holds " + std::to_string(values.size()) + " values for " +
                                                     std::to_string(types.size()) + " properties");
      for (std::size_t k = 0; k < values.size(); ++k) {
        const std::string& v = values[k];
        const std::string& ty = types[k];
        const bool ok = ty == "REAL" ? isReal(v)
                        : ty == "INTEGER" ? isInt(v)
                        : ty == "BOOLEAN" ? (v == "0" || v == "1")
                        : ty == "ENUM" ? (isInt(v) && std::size_t(std::atoi(v.c_str())) < enum_values)
                                       : true;
        if (!ok) return fail("value '" + v + "' of " + s.run_columns[s.run_columns.size() - types.size() + k] +
                             " is not a " + ty);
      }
      ++s.runs;
    }
    if (i >= lines.size() || lines[i] != ".") return fail("expected '.' after the runs");
    ++i;
  }
  return s;
}

}  // namespace fewgrasp::test
