// libFuzzer: a dataset <stem>_label.yaml (docs/dataset-format.md) read as `dataset` reads it.
#include "fewgrasp/pipeline/yaml_config.h"
#include "format.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  fewgrasp::fuzz::expectOnlyInputErrors([&] {
    fewgrasp::YamlConfig cfg = fewgrasp::YamlConfig::parse(text, "fuzz_label.yaml");
    fewgrasp::dataset::ExampleData example;
    fewgrasp::dataset::detail::readLabel(cfg, example);
    cfg.throwIfProblems();
  });
  return 0;
}
