#include "fewgrasp/core/support_set.h"

#include <algorithm>

#include "fewgrasp/core/error.h"

namespace fewgrasp {

int SupportSet::branches() const {
  std::size_t n = 0;
  for (const auto& e : examples) n = std::max(n, e.targets.size());
  return int(n);
}

void SupportSet::validate() const {
  if (examples.empty()) throw UsageError("SupportSet '" + task_id + "': no examples");
  const std::size_t n = examples[0].targets.size();
  for (const auto& e : examples) {
    if (e.targets.size() != n)
      throw UsageError("SupportSet '" + task_id + "': examples disagree on the number of targets");
    e.image.validate();
  }
}

}  // namespace fewgrasp
