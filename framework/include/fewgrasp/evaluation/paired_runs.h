#pragma once
/// @file Two pipeline runs on the same scenes, side by side: each run's success rate with its
/// Wilson interval and McNemar's exact test on the episodes both ran (paired by episode id).
#include <filesystem>
#include <string>
#include <vector>

#include "fewgrasp/evaluation/statistics.h"

namespace fewgrasp::evaluation {

/// One run's episodes as `fewgrasp run` writes them into results.csv: id and success.
struct RunOutcomes {
  std::filesystem::path file;
  std::vector<std::string> ids;
  std::vector<bool> success;
};

/// Reads the `id` and `success` columns of a results.csv. Throws InputError naming the file
/// (and the line) for a missing column, a success value other than 0 or 1, or a repeated id.
RunOutcomes readRunOutcomes(const std::filesystem::path& results_csv);

/// The comparison of run A with run B over the episode ids both hold, in A's order.
struct PairedRuns {
  RateInterval a, b;             ///< success rates over the paired episodes
  PairedComparison test;         ///< McNemar's exact test
  std::size_t only_in_a = 0, only_in_b = 0;  ///< episodes without a partner (left out)
};
/// Pairs the episodes by id. Throws InputError when no id is common to both.
PairedRuns pairRuns(const RunOutcomes& a, const RunOutcomes& b);

/// A Markdown table of the comparison, labelled with the two names.
std::string formatPairedRuns(const PairedRuns& r, const std::string& name_a, const std::string& name_b);

}  // namespace fewgrasp::evaluation
