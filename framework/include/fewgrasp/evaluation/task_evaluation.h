#pragma once
/// @file Running a policy on the tasks of a dataset split and judging it with the paper's metric.
#include <optional>
#include <string>
#include <vector>

#include "fewgrasp/dataset/dataset.h"
#include "fewgrasp/decoder/decoder.h"
#include "fewgrasp/evaluation/landing.h"
#include "fewgrasp/evaluation/metric.h"
#include "fewgrasp/policy/policy.h"

namespace fewgrasp::evaluation {

/// The metric's grid: positions and widths are judged in cells of image_width / 28 pixels
/// (2 cells = 7.1 % of the image, as in the paper), whatever the policy's map resolution.
inline constexpr int kMetricGridCells = 28;

/// One query example of a task, judged.
struct ExampleResult {
  std::string example_id;
  std::vector<std::optional<PlanarGrasp>> predictions;  ///< per branch
  std::vector<std::vector<PlanarGrasp>> truths;         ///< per branch
  ExampleJudgement judgement;
  std::vector<GraspLanding> landings;                   ///< per branch: what each prediction grasped
};

/// One task: adapt on its first `shots` support examples, then judge every query example.
struct TaskResult {
  std::string task_id;
  int shots = 0;
  std::vector<ExampleResult> examples;
  int successes() const;
};

/// Adapts `policy` to the task (unless it needs no support), predicts each query and reads one
/// grasp per branch: the first grasp `decoder` returns for it or, without a decoder, the
/// argmax of grasp-primitive maps. Throws InputError from the dataset for unreadable files.
TaskResult evaluateTask(Policy& policy, const dataset::Task& task, int shots, const CameraModel& camera,
                        const Decoder* decoder = nullptr, const GraspTolerance& tolerance = {});

}  // namespace fewgrasp::evaluation
