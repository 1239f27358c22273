#include "fewgrasp/plugin/plugin_api.h"
#include "upright_place_executor.h"

FEWGRASP_PLUGIN_ENTRY(registerPlugins) {
  registerPlugins.add<fewgrasp::upright_place::UprightPlaceExecutor>(
      "upright_place", "1.0.0",
      "Two-point grasp (p1 grasp, p2 head) and upright placement; success = head up within tolerance",
      fewgrasp::upright_place::UprightPlaceExecutor::schema());
}
