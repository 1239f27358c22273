// Registers the two_point decoder.
#include "two_point_decoder.h"

FEWGRASP_PLUGIN_ENTRY(reg) {
  reg.add<fewgrasp::two_point::TwoPointDecoder>(
      "two_point", "1.0.0", "Pose-relevant grasping (§IV-F): p1 from o1, p2 from o2, object angle in [0, 360)",
      fewgrasp::two_point::TwoPointDecoder::schema());
}
