// libFuzzer: a dataset task.yaml read as `dataset` reads it.
#include "fewgrasp/pipeline/yaml_config.h"
#include "format.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  fewgrasp::fuzz::expectOnlyInputErrors([&] {
    fewgrasp::YamlConfig cfg = fewgrasp::YamlConfig::parse(text, "task.yaml");
    fewgrasp::dataset::Task task;
    fewgrasp::dataset::detail::readTask(cfg, "/nonexistent/train/task_000", "train", task);
    cfg.throwIfProblems();
  });
  return 0;
}
