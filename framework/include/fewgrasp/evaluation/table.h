#pragma once
/// @file Success tables in the layout of the paper's Table I, as Markdown and CSV.
///
///     | Method | Shots | TS1 N | TS1 C | TS1 D | TS2 N | TS2 C | TS2 D | Noise | Trained |
///     | IGML-P | 5-shot | 95.0% (57/60) | ... |
#include <array>
#include <map>
#include <string>
#include <vector>

namespace fewgrasp::evaluation {

/// Successes out of trials.
struct Count {
  int successes = 0;
  int trials = 0;
  double rate() const { return trials ? double(successes) / trials : 0.0; }
  void add(bool success) { trials += 1; successes += success ? 1 : 0; }
  /// "95.0% (57/60)", or "–" with no trials.
  std::string toString() const;
};

/// The standard columns of Table I, in order.
std::vector<std::string> tableIColumns();  // TS1 N, TS1 C, TS1 D, TS2 N, TS2 C, TS2 D, Noise, Trained

/// The Table I column of a task of `split` with clutter `clutter` ("N", "C" or "D"): "TS1 N",
/// ..., "Noise", "Trained" for the seen families; "U-TS1 N", "U-TS2 N", "U-Val N" for the
/// held-out families' test1_unseen, test2_unseen and val_unseen. Throws InputError naming the
/// known splits for any other split.
std::string tableColumn(const std::string& split, const std::string& clutter);
/// The columns of the given splits in Table I order: seen families first, then unseen, so the
/// two stand side by side. Throws InputError for an unknown split.
std::vector<std::string> tableColumns(const std::vector<std::string>& splits);

/// Rows (method, shots) by columns of counts. Columns not in the header are rejected.
class SuccessTable {
 public:
  /// `row_headers` name the two keys of a row in the Markdown header ("Method", "Shots").
  explicit SuccessTable(std::vector<std::string> columns = tableIColumns(),
                        std::array<std::string, 2> row_headers = {"Method", "Shots"});
  const std::vector<std::string>& columns() const { return columns_; }
  /// The count of a cell, creating the row on first use; throws UsageError for an unknown column.
  Count& at(const std::string& method, const std::string& shots, const std::string& column);
  /// Count of a cell, or an empty count.
  Count get(const std::string& method, const std::string& shots, const std::string& column) const;
  /// Rows in insertion order.
  std::vector<std::pair<std::string, std::string>> rows() const { return row_order_; }
  /// A Markdown table; empty cells are "–".
  std::string toMarkdown() const;
  /// "method,shots,column,successes,trials,rate" one line per filled cell.
  std::string toCsv() const;

 private:
  std::vector<std::string> columns_;
  std::array<std::string, 2> row_headers_;
  std::vector<std::pair<std::string, std::string>> row_order_;
  std::map<std::pair<std::string, std::string>, std::map<std::string, Count>> cells_;
};

}  // namespace fewgrasp::evaluation
