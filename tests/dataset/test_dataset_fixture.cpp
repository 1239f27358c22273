#include "test_dataset_fixture.h"

#include <cstdlib>
#include <unistd.h>

#include "fewgrasp/dataset/generator.h"
#include "fewgrasp/pipeline/yaml_config.h"

namespace fs = std::filesystem;

namespace fewgrasp::dataset_test {

namespace {
struct Cleanup {
  std::vector<fs::path> paths;
  ~Cleanup() {
    std::error_code ec;
    for (const auto& p : paths) fs::remove_all(p, ec);
  }
};
Cleanup& cleanup() {
  static Cleanup c;
  return c;
}
}  // namespace

world::WorldConfig smallConfig() {
  const std::string text = R"(
name: small
seed: 3
catalogue: {train_objects: 10, test_objects: 8}
splits:
  train: {pool: train, tasks: 2, clutter: [N, D], support: 2, query: 1, training: 3}
  test1: {pool: test, tasks: 1, clutter: [C], support: 2, query: 2}
  test2: {pool: test, tasks: 1, clutter: [D], support: 2, query: 2, query_distractors: from_support}
  noise: {pool: test, tasks: 1, clutter: [N], support: 2, query: 2, noise: true}
)";
  YamlConfig cfg = YamlConfig::parse(text, "small.yaml");
  return world::WorldConfig::read(cfg);
}

fs::path tempFolder(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("fewgrasp_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  cleanup().paths.push_back(p);
  return p;
}

const fs::path& smallDataset() {
  static const fs::path p = [] {
    const fs::path dir = tempFolder("small_dataset");
    dataset::generate(smallConfig(), dir, false);
    return dir;
  }();
  return p;
}

}  // namespace fewgrasp::dataset_test
