// Registers the ompl_ur5 planner.
#include "ompl_ur5_planner.h"

FEWGRASP_PLUGIN_ENTRY(reg) {
  reg.add<fewgrasp::ompl_ur5::OmplUr5Planner>(
      "ompl_ur5", "1.0.0", "UR5 pick and place: OMPL joint-space legs, straight-line approach, FCL checks",
      fewgrasp::ompl_ur5::OmplUr5Planner::schema());
}
