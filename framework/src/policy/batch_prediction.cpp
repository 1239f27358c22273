#include "fewgrasp/policy/batch_prediction.h"

namespace fewgrasp {

// Out of line, as Policy's: one vtable and type_info in libfewgrasp for dynamic_cast across plugins.
BatchPredictingPolicy::~BatchPredictingPolicy() = default;

std::vector<GraspMaps> predictAll(Policy& policy, const std::vector<const RgbdImage*>& images) {
  if (auto* batched = dynamic_cast<BatchPredictingPolicy*>(&policy)) return batched->predictBatch(images);
  std::vector<GraspMaps> maps;
  maps.reserve(images.size());
  for (const RgbdImage* image : images) maps.push_back(policy.predict(*image));
  return maps;
}

}  // namespace fewgrasp
