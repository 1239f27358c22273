// Registers the GR-ConvNet policy.
#include "grconvnet_policy.h"

FEWGRASP_PLUGIN_ENTRY(reg) {
  reg.add<fewgrasp::grconvnet::GrConvNetPolicy>(
      "grconvnet", "1.0.0", "GR-ConvNet3 (Kumra 2020): indiscriminate quality/angle/width maps",
      fewgrasp::grconvnet::GrConvNetPolicy::schema());
}
