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

void MultiStepSchedule::declare(plugin::ParamSchema& schema, const std::string& name, double default_rate,
                                double min_rate, const std::string& doc) {
  schema.number(name, default_rate, doc).range(min_rate, 1.0);
  schema.integers(name + "_milestones", std::vector<std::int64_t>{},
                  "steps after which " + name + " is multiplied by " + name + "_gamma (ascending; PyTorch's MultiStepLR)")
      .atLeast(1);
  schema.number(name + "_gamma", 0.1, "factor applied to " + name + " at each milestone").range(1e-6, 1.0);
}

MultiStepSchedule MultiStepSchedule::read(const plugin::Params& params, const std::string& name,
                                          const std::string& where) {
  MultiStepSchedule s;
  s.base = params.get<double>(name);
  s.milestones = params.get<std::vector<std::int64_t>>(name + "_milestones");
  s.gamma = params.get<double>(name + "_gamma");
  s.validate(where + ": training." + name + "_milestones");
  return s;
}

}  // namespace fewgrasp::learning
