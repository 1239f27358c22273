#include "experiment_scenes.h"
#include "fewgrasp/plugin/plugin_api.h"

FEWGRASP_PLUGIN_ENTRY(registerPlugins) {
  registerPlugins.add<fewgrasp::experiment_scenes::ExperimentScenes>(
      "experiment_scenes", "1.0.0",
      "Scenes of the paper's robot experiments (pick and place, single objects, clutter, upright, insertion)",
      fewgrasp::experiment_scenes::ExperimentScenes::schema());
}
