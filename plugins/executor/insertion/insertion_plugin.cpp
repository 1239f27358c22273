#include "fewgrasp/plugin/plugin_api.h"
#include "insertion_executor.h"

FEWGRASP_PLUGIN_ENTRY(registerPlugins) {
  registerPlugins.add<fewgrasp::insertion::InsertionExecutor>(
      "insertion", "1.0.0",
      "Grasp a peg (p1, tip p2), find the hole in depth, turn the peg tip down and insert it; success within tolerances",
      fewgrasp::insertion::InsertionExecutor::schema());
}
