// libFuzzer: a pipeline file, validated against the plugins of the build (scripts/fuzz.sh).
#include "fewgrasp/pipeline/pipeline.h"
#include "fewgrasp/plugin/registry.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fewgrasp::plugin::Registry registry{std::vector<std::filesystem::path>{}};  // no plugins
  const auto file = fewgrasp::fuzz::writeScratch("pipeline.yaml", data, size);
  fewgrasp::fuzz::expectOnlyInputErrors([&] { fewgrasp::loadPipeline(file, registry); });
  return 0;
}
