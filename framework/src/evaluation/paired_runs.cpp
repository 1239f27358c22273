#include "fewgrasp/evaluation/paired_runs.h"

#include <map>
#include <sstream>

#include <fmt/format.h>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/csv.h"
#include "fewgrasp/core/error.h"

namespace fewgrasp::evaluation {

RunOutcomes readRunOutcomes(const std::filesystem::path& file) {
  RunOutcomes r;
  r.file = file;
  std::istringstream in(readTextFile(file));
  std::string line;
  if (!std::getline(in, line))
    throw InputError(fmt::format("{}: empty; expected a results.csv with a header line (episode,id,success,...)",
                                 file.string()));
  const std::vector<std::string> header = splitCsvLine(line);
  int id_col = -1, success_col = -1;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "id") id_col = int(i);
    if (header[i] == "success") success_col = int(i);
  }
  if (id_col < 0 || success_col < 0)
    throw InputError(fmt::format("{}:1: header has no {} column; expected the results.csv of `fewgrasp run`",
                                 file.string(), id_col < 0 ? "'id'" : "'success'"));
  std::map<std::string, int> seen;
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> f = splitCsvLine(line);
    if (int(f.size()) <= std::max(id_col, success_col))
      throw InputError(fmt::format("{}:{}: {} fields; the header names {}", file.string(), n, f.size(), header.size()));
    const std::string& id = f[std::size_t(id_col)];
    const std::string& s = f[std::size_t(success_col)];
    if (s != "0" && s != "1")
      throw InputError(fmt::format("{}:{}: success = '{}'; expected 0 or 1", file.string(), n, s));
    if (const auto it = seen.find(id); it != seen.end())
      throw InputError(fmt::format("{}:{}: episode id '{}' repeats line {}; expected one row per episode",
                                   file.string(), n, id, it->second));
    seen[id] = n;
    r.ids.push_back(id);
    r.success.push_back(s == "1");
  }
  return r;
}

PairedRuns pairRuns(const RunOutcomes& a, const RunOutcomes& b) {
  std::map<std::string, bool> in_b;
  for (std::size_t i = 0; i < b.ids.size(); ++i) in_b[b.ids[i]] = b.success[i];
  std::vector<bool> pa, pb;
  PairedRuns r;
  for (std::size_t i = 0; i < a.ids.size(); ++i) {
    const auto it = in_b.find(a.ids[i]);
    if (it == in_b.end()) { ++r.only_in_a; continue; }
    pa.push_back(a.success[i]);
    pb.push_back(it->second);
  }
  r.only_in_b = b.ids.size() - pa.size();
  if (pa.empty())
    throw InputError(fmt::format("{} and {}: no episode id in common; expected two runs on the same scenes",
                                 a.file.string(), b.file.string()));
  std::size_t sa = 0, sb = 0;
  for (std::size_t i = 0; i < pa.size(); ++i) { sa += pa[i]; sb += pb[i]; }
  r.a = wilsonInterval(sa, pa.size());
  r.b = wilsonInterval(sb, pb.size());
  r.test = mcnemarExact(pa, pb);
  return r;
}

std::string formatPairedRuns(const PairedRuns& r, const std::string& name_a, const std::string& name_b) {
  std::ostringstream s;
  s << "| run | episodes succeeded (Wilson 95 %) |\n|---|---|\n"
    << "| A: " << name_a << " | " << formatRate(r.a) << " |\n"
    << "| B: " << name_b << " | " << formatRate(r.b) << " |\n\n"
    << fmt::format("Paired over {} episodes: A only {}, B only {}; McNemar exact two-sided p = {:.4g}.",
                   r.test.trials, r.test.a_only, r.test.b_only, r.test.p_value);
  if (r.only_in_a + r.only_in_b > 0)
    s << fmt::format(" Left out without a partner: {} of A, {} of B.", r.only_in_a, r.only_in_b);
  s << "\n";
  return s.str();
}

}  // namespace fewgrasp::evaluation
