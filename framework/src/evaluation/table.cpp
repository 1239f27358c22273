#include "fewgrasp/evaluation/table.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "fewgrasp/core/csv.h"
#include "fewgrasp/core/error.h"

namespace fewgrasp::evaluation {

std::string Count::toString() const {
  if (trials == 0) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f%% (%d/%d)", 100.0 * rate(), successes, trials);
  return buf;
}

std::vector<std::string> tableIColumns() {
  return {"TS1 N", "TS1 C", "TS1 D", "TS2 N", "TS2 C", "TS2 D", "Noise", "Trained"};
}

SuccessTable::SuccessTable(std::vector<std::string> columns) : columns_(std::move(columns)) {
  if (columns_.empty()) throw UsageError("SuccessTable: no columns");
}

Count& SuccessTable::at(const std::string& method, const std::string& shots, const std::string& column) {
  if (std::find(columns_.begin(), columns_.end(), column) == columns_.end())
    throw UsageError("SuccessTable: unknown column '" + column + "'");
  const auto key = std::make_pair(method, shots);
  if (!cells_.count(key)) row_order_.push_back(key);
  return cells_[key][column];
}

Count SuccessTable::get(const std::string& method, const std::string& shots, const std::string& column) const {
  auto r = cells_.find({method, shots});
  if (r == cells_.end()) return {};
  auto c = r->second.find(column);
  return c == r->second.end() ? Count{} : c->second;
}

std::string SuccessTable::toMarkdown() const {
  std::ostringstream s;
  s << "| Method | Shots |";
  for (const auto& c : columns_) s << " " << c << " |";
  s << "\n|---|---|";
  for (std::size_t i = 0; i < columns_.size(); ++i) s << "---|";
  s << "\n";
  for (const auto& [method, shots] : row_order_) {
    s << "| " << method << " | " << shots << " |";
    for (const auto& c : columns_) s << " " << get(method, shots, c).toString() << " |";
    s << "\n";
  }
  return s.str();
}

std::string SuccessTable::toCsv() const {
  std::ostringstream s;
  s << "method,shots,column,successes,trials,rate\n";
  for (const auto& [method, shots] : row_order_)
    for (const auto& c : columns_) {
      const Count n = get(method, shots, c);
      if (n.trials == 0) continue;
      char rate[32];
      std::snprintf(rate, sizeof rate, "%.4f", n.rate());
      s << csvField(method) << "," << csvField(shots) << "," << csvField(c) << "," << n.successes << "," << n.trials << "," << rate << "\n";
    }
  return s.str();
}

}  // namespace fewgrasp::evaluation
