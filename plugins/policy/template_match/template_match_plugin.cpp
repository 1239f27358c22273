// Registers the template-matching instance baseline.
#include "template_match_policy.h"

FEWGRASP_PLUGIN_ENTRY(reg) {
  reg.add<fewgrasp::template_match::TemplateMatchPolicy>(
      "template_match", "1.0.0",
      "Non-learned instance baseline: rotated template matching of the support crop, grasp carried along",
      fewgrasp::template_match::TemplateMatchPolicy::schema());
}
