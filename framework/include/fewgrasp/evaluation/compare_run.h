#pragma once
/// @file Running several policies on the same test sets and writing the side-by-side tables.
///
/// Protocol. Every method sees the same tasks, the same support examples (the first k of each
/// task) and the same query examples, in the same order, with the same seed. A method that
/// needs support gets one row per shot count ("1-shot", "5-shot"); an indiscriminate one
/// (GR-ConvNet) gets a single row ("no support"). Branch b of an instance-aware method is
/// the first decoded grasp with branch b; an indiscriminate method has no notion of o1 or o2,
/// so its b-th best grasp is its guess for branch b (a chance-level baseline, as the paper's
/// point is that indiscriminate grasping does not solve instance grasping). Independently,
/// every method's single best grasp is judged against every labelled grasp of every object
/// in the scene: the "any object" (indiscriminate) success of the Table II-like summary.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fewgrasp/dataset/dataset.h"
#include "fewgrasp/evaluation/compare_config.h"
#include "fewgrasp/evaluation/landing.h"
#include "fewgrasp/evaluation/metric.h"
#include "fewgrasp/evaluation/table.h"

namespace fewgrasp::evaluation {

/// One query example judged for one method.
struct ComparedExample {
  std::string method, shots, split, task_id, example_id;
  dataset::Clutter clutter = dataset::Clutter::NonCluttered;
  std::vector<std::optional<PlanarGrasp>> predictions;
  std::vector<std::vector<PlanarGrasp>> truths;
  ExampleJudgement judgement;
  std::vector<GraspLanding> landings;  ///< per branch (as predictions): what each prediction grasped
  bool any_object_correct = false;  ///< best grasp right for some object
  double predict_ms = 0;
};

/// Branch predictions from decoded grasps, by the protocol above.
std::vector<std::optional<PlanarGrasp>> assignBranches(const std::vector<DecodedGrasp>& grasps, int branches,
                                                       bool instance_aware);

/// Indiscriminate grasping of one method on the single-object scenes.
struct SingleObjectRow {
  std::string method;
  Count success;
  std::map<std::string, Count> by_family;
  double predict_ms = 0;  ///< mean
};

/// Everything a comparison produced.
struct ComparisonResult {
  std::vector<SingleObjectRow> single_object;
  SuccessTable table;
  std::vector<ComparedExample> examples;
  std::string markdown;  ///< Table I-like plus Table II-like summary
  std::filesystem::path table_markdown, table_csv, results_csv, figures_dir;
  std::vector<std::filesystem::path> figures;
};

/// The Table II-like summary: per method row, instance success on non-cluttered scenes
/// (both test sets), on all scenes, the any-object success and the mean prediction time.
std::string summaryMarkdown(const std::vector<ComparedExample>& examples);
/// One line per judged example with both branches' status, errors, predictions and landings.
std::string resultsCsv(const std::vector<ComparedExample>& examples);

/// The single-object table: per method, overall and per family.
std::string singleObjectMarkdown(const std::vector<SingleObjectRow>& rows);

/// Runs the comparison and writes table.md, table.csv, results.csv, single_object.csv (when
/// single-object scenes are configured) and figures/<split>_<task>.png
/// into config.output. `max_tasks` > 0 overrides the config's.
ComparisonResult runComparison(const CompareConfig& config, const plugin::Registry& registry, int max_tasks = 0);

}  // namespace fewgrasp::evaluation
