// libFuzzer: the dataset's PNG reader (bounded header check, then OpenCV's decoder).
#include <opencv2/imgcodecs.hpp>

#include "fewgrasp/core/input_file.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fewgrasp::fuzz::writeScratch("image.png", data, size);
  fewgrasp::fuzz::expectOnlyInputErrors([&] { fewgrasp::readPngBounded(file, cv::IMREAD_UNCHANGED); });
  return 0;
}
