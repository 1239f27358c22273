#include "fewgrasp/evaluation/task_evaluation.h"

#include "fewgrasp/core/error.h"
#include "fewgrasp/evaluation/primitive_decoding.h"
#include "fewgrasp/policy/batch_prediction.h"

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
  // The queries go to the policy a few at a time (predictAll: one batch where the policy takes
  // batches), few enough that eight dihedral views of each stay small in memory.
  constexpr std::size_t kQueriesPerBatch = 4;
  for (std::size_t first = 0; first < task.query.size(); first += kQueriesPerBatch) {
    std::vector<dataset::ExampleData> loaded;
    std::vector<const RgbdImage*> images;
    for (std::size_t i = first; i < std::min(task.query.size(), first + kQueriesPerBatch); ++i)
      loaded.push_back(task.query[i].load(camera));
    for (const auto& d : loaded) images.push_back(&d.image);
    const std::vector<GraspMaps> all_maps = predictAll(policy, images);
    for (std::size_t j = 0; j < loaded.size(); ++j) {
      const dataset::Example& ex = task.query[first + j];
      const dataset::ExampleData& data = loaded[j];
      const GraspMaps& maps = all_maps[j];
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
  }
  return result;
}

}  // namespace fewgrasp::evaluation
