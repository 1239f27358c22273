#pragma once
/// @file Everything that defines a synthetic world: camera, catalogue, splits, scenes, noise.
/// Read from YAML (examples/datasets/default.yaml documents every key).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "fewgrasp/core/camera.h"
#include "fewgrasp/world/arrangement.h"
#include "fewgrasp/world/catalogue.h"
#include "fewgrasp/world/clutter.h"
#include "fewgrasp/world/renderer.h"

namespace fewgrasp {
class YamlConfig;
}

namespace fewgrasp::world {

/// Which distractors a split's query scenes may hold.
enum class QueryDistractors {
  Any,          ///< any object of the pool (Test Set 1: need not belong to d_sup)
  FromSupport,  ///< only objects seen in the support scenes, d_sup (Test Set 2)
};

/// Every split a world may have, in generation order: train, test1, test2, noise (the paper's
/// Table I on seen families), then val_unseen, test1_unseen, test2_unseen (held-out families).
const std::vector<std::string>& splitNames();
/// The only pool a split may draw from: train for train, test for test1 / test2 / noise,
/// unseen_validation for val_unseen, unseen_test for test1_unseen / test2_unseen. Throws
/// InputError naming the split names for an unknown split.
Pool splitPool(const std::string& split);

/// One split of tasks.
struct SplitConfig {
  std::string name;                 ///< one of splitNames()
  Pool pool = Pool::Train;
  int tasks = 0;
  std::vector<Clutter> clutter_cycle;  ///< task i gets clutter_cycle[i % size]
  int support = 5;                  ///< support examples per task
  int query = 6;                    ///< query examples per task (train: held out)
  int training = 0;                 ///< train only: meta-training examples per task
  bool noise = false;
  QueryDistractors query_distractors = QueryDistractors::Any;
  /// Share of the examples rendered with the `noise` options (lighting, shadows, depth noise
  /// and holes, another table), drawn per example: training that sees many looks does not
  /// learn one renderer's. 0 for the test splits, whose look is part of their definition.
  double look_variation = 0;
  /// Camera pose varied per example (training: nothing may depend on one camera pose): the
  /// camera rises or sinks by up to this much (uniform in [-h, h], metres) ...
  double camera_height_jitter_m = 0;
  /// ... and tilts by up to this angle (uniform in [0, t] degrees) about a random horizontal
  /// axis through its centre. 0 and 0: every example through the configured camera.
  double camera_tilt_jitter_deg = 0;
  int examples() const { return training > 0 ? training + query : support + query; }
};

/// The whole world definition.
struct WorldConfig {
  std::string name = "default";
  std::uint64_t seed = 1;
  CameraModel camera;               ///< defaultCamera() unless configured
  CatalogueOptions catalogue;
  ArrangementOptions arrangement;
  NoiseOptions noise;               ///< applied to the scenes of tasks of noise splits
  double min_target_visible = 0.9;  ///< a target must show at least this share of itself
  std::vector<SplitConfig> splits;
  int png_compression = 1;          ///< zlib level 0..9 for written PNGs

  /// The paper's layout: train 150 x (39 + 2) (half of the examples with varied looks),
  /// test1 / test2 30 x (5 + 6) with 10 N / 10 C / 10 D, noise 3 x (5 + 6); 122 train and 47
  /// test objects of the seen families plus 60 assemblies for training; and the unseen-family
  /// splits val_unseen 24 x (5 + 6), test1_unseen / test2_unseen 30 x (5 + 6) of 16 and 48
  /// objects of held-out families.
  static WorldConfig paperDefaults();
  /// Reads a YAML file; every problem (file:line, key, value, expectation) in one error.
  static WorldConfig load(const std::filesystem::path& file);
  /// Reads from an already parsed config (problems are recorded in `config`).
  static WorldConfig read(YamlConfig& config);
  /// Throws InputError for inconsistent values (split names, counts).
  void validate() const;
  const SplitConfig* split(const std::string& name) const;
  /// The YAML text that load() would read back to this config (recorded in dataset.yaml).
  std::string toYaml() const;
};

}  // namespace fewgrasp::world
