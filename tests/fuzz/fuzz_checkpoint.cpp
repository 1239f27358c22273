// libFuzzer: a checkpoint file (learning/checkpoint.h) as `train --resume` and the policies load it.
#include "fewgrasp/learning/checkpoint.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fewgrasp::fuzz::writeScratch("checkpoint.pt", data, size);
  fewgrasp::fuzz::expectOnlyInputErrors([&] { fewgrasp::learning::loadCheckpoint(file); });
  return 0;
}
