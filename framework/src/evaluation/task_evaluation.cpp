#include "fewgrasp/evaluation/task_evaluation.h"

#include "fewgrasp/core/error.h"
#include "fewgrasp/evaluation/primitive_decoding.h"

namespace fewgrasp::evaluation {

int TaskResult::successes() const {
  int n = 0;
  for (const auto& e : examples) n += e.judgement.success() ? 1 : 0;
  return n;
}

TaskResult evaluateTask(Policy& policy, const dataset::Task& task, int shots, const CameraModel& camera,
                        const Decoder* decoder, const GraspTolerance& tolerance) {
  TaskResult result;
  result.task_id = task.id;
  result.shots = shots;
  const PolicyInfo info = policy.info();
  if (info.needs_support) policy.adapt(task.supportSet(shots, camera));
  else policy.reset();
  for (const dataset::Example& ex : task.query) {
    const dataset::ExampleData data = ex.load(camera);
    const GraspMaps maps = policy.predict(data.image);
    ExampleResult er;
    er.example_id = ex.id;
    const int branches = 2;
    std::vector<DecodedGrasp> decoded;
    if (decoder) decoded = decoder->decode(maps, data.image);
    for (int b = 0; b < branches; ++b) {
      std::vector<PlanarGrasp> truth;
      if (const dataset::ObjectLabel* t = data.target(b))
        for (const auto& g : t->target_grasps) truth.push_back(g.grasp);
      if (truth.empty())
        throw InputError(ex.id + ": target o" + std::to_string(b + 1) + " has no labelled target grasp");
      er.truths.push_back(truth);
      std::optional<PlanarGrasp> pred;
      if (decoder) {
        for (const auto& d : decoded)
          if (d.branch == b) { pred = d.pixel; break; }
      } else if (b < int(maps.branches.size())) {
        pred = bestPrimitiveGrasp(maps, b);
      }
      er.predictions.push_back(pred);
    }
    const double cell_px = double(data.image.width()) / kMetricGridCells;
    er.judgement = judgeExample(er.predictions, er.truths, cell_px, tolerance);
    // A centre within one cell of an object's mask is on that object.
    for (int b = 0; b < branches; ++b) er.landings.push_back(landingOf(er.predictions[b], b, data, cell_px));
    result.examples.push_back(std::move(er));
  }
  return result;
}

}  // namespace fewgrasp::evaluation
