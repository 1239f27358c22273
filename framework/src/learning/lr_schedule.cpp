#include "fewgrasp/learning/lr_schedule.h"

#include "fewgrasp/core/error.h"

namespace fewgrasp::learning {

double MultiStepSchedule::at(std::size_t step) const {
  double rate = base;
  for (const std::int64_t m : milestones)
    if (std::int64_t(step) >= m) rate *= gamma;
  return rate;
}

void MultiStepSchedule::validate(const std::string& where) const {
  for (std::size_t i = 1; i < milestones.size(); ++i)
    if (milestones[i] <= milestones[i - 1])
      throw InputError(where + ": " + std::to_string(milestones[i]) + " follows " +
                       std::to_string(milestones[i - 1]) + "; expected strictly ascending step numbers");
}

}  // namespace fewgrasp::learning
