#include "fewgrasp/plugin/plugin_api.h"
#include "pick_executor.h"

FEWGRASP_PLUGIN_ENTRY(registerPlugins) {
  registerPlugins.add<fewgrasp::pick::PickExecutor>(
      "pick", "1.0.0",
      "Pick and place in a synthetic world: adapt, decode, threshold, plan, grasp with physics, place, look again",
      fewgrasp::pick::PickExecutor::schema());
}
