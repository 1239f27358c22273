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

namespace {

// Splits in column order with their column prefix; "" for a split with one column.
struct SplitColumns {
  const char* split;
  const char* prefix;
};
constexpr SplitColumns kSplitColumns[] = {{"test1", "TS1"},       {"test2", "TS2"},         {"noise", ""},
                                          {"train", ""},          {"test1_unseen", "U-TS1"}, {"test2_unseen", "U-TS2"},
                                          {"val_unseen", "U-Val"}};

const SplitColumns& splitColumns(const std::string& split) {
  for (const auto& s : kSplitColumns)
    if (split == s.split) return s;
  std::string names;
  for (const auto& s : kSplitColumns) names += std::string(names.empty() ? "" : ", ") + s.split;
  throw InputError("split '" + split + "': no Table I column; expected one of " + names);
}

}  // namespace

std::string tableColumn(const std::string& split, const std::string& clutter) {
  const SplitColumns& s = splitColumns(split);
  if (split == "noise") return "Noise";
  if (split == "train") return "Trained";
  return std::string(s.prefix) + " " + clutter;
}

std::vector<std::string> tableColumns(const std::vector<std::string>& splits) {
  for (const auto& s : splits) splitColumns(s);  // throws for an unknown split
  std::vector<std::string> out;
  for (const auto& s : kSplitColumns) {
    if (std::find(splits.begin(), splits.end(), s.split) == splits.end()) continue;
    if (*s.prefix == '\0') out.push_back(tableColumn(s.split, "N"));
    else
      for (const char* c : {"N", "C", "D"}) out.push_back(tableColumn(s.split, c));
  }
  return out;
}

SuccessTable::SuccessTable(std::vector<std::string> columns, std::array<std::string, 2> row_headers)
    : columns_(std::move(columns)), row_headers_(std::move(row_headers)) {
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
  s << "| " << row_headers_[0] << " | " << row_headers_[1] << " |";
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
