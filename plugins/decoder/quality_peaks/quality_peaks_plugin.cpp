// Registers the quality_peaks decoder.
#include "quality_peaks_decoder.h"

FEWGRASP_PLUGIN_ENTRY(reg) {
  reg.add<fewgrasp::quality_peaks::QualityPeaksDecoder>(
      "quality_peaks", "1.0.0", "GR-ConvNet post-processing: Gaussian filtering, quality peaks",
      fewgrasp::quality_peaks::QualityPeaksDecoder::schema());
}
