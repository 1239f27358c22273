#include "fewgrasp/execution/gripper.h"

#include <string>

#include "fewgrasp/core/error.h"

namespace fewgrasp::execution {

void GripperModel::validate() const {
  const std::pair<const char*, double> positive[] = {
      {"stroke_m", stroke_m},           {"finger_thickness_m", finger_thickness_m},
      {"finger_width_m", finger_width_m}, {"finger_length_m", finger_length_m},
      {"palm_width_m", palm_width_m},   {"grip_force_n", grip_force_n},
      {"pad_torsion_radius_m", pad_torsion_radius_m}};
  for (const auto& [name, value] : positive)
    if (!(value > 0))
      throw UsageError(std::string("GripperModel::") + name + " = " + std::to_string(value) + "; expected > 0");
  if (!(contact_tolerance_m >= 0))
    throw UsageError("GripperModel::contact_tolerance_m = " + std::to_string(contact_tolerance_m) + "; expected >= 0");
}

}  // namespace fewgrasp::execution
