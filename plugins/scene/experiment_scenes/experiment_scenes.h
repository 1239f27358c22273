#pragma once
/// @file `experiment_scenes`: the scenes of the paper's robot experiments (§IV-C to §IV-F),
/// built from the world's object families, each episode a live world::SyntheticEnvironment.
#include <memory>
#include <string>
#include <vector>

#include "fewgrasp/scene/scene_source.h"
#include "fewgrasp/world/arrangement.h"
#include "fewgrasp/world/renderer.h"

namespace fewgrasp::experiment_scenes {

/// Which experiment the scenes are for.
enum class Scenario {
  PickPlace,  ///< a kind of target (several copies) and its box (o2) among distractors; with
              ///< `ordered`, one target of every family, to be picked in the families' order
  Single,     ///< one object alone at a random pose (indiscriminate grasping, Table III)
  Clutter,    ///< many objects in dense clutter, nothing demonstrated (clearing the table)
  Upright,    ///< a bottle or mug (p1 grasp, p2 head) among a few distractors
  Insertion,  ///< a peg (p1 grasp, p2 tip) and a block with a hole it fits, three distractors
};

/// Scenes of one scenario; episode i with seed s is the same every time it is opened.
/// Support examples (for the scenarios that have a target) are rendered from other random
/// arrangements of the same target objects, demonstrating their designated point; in the
/// two-point scenarios (upright, insertion) branch 1 demonstrates p2 of the same object.
class ExperimentScenes : public SceneSource {
 public:
  explicit ExperimentScenes(const plugin::Params& params);
  static plugin::ParamSchema schema();
  std::size_t episodeCount() const override { return std::size_t(episodes_); }
  std::unique_ptr<Environment> open(std::size_t index, std::uint64_t seed) override;

 private:
  Scenario scenario_;
  std::string scenario_name_;
  int episodes_, objects_, support_, copies_, distractors_;
  std::uint64_t world_seed_;
  std::vector<std::string> families_;
  world::Clutter clutter_;
  bool noise_, ordered_;
  world::ArrangementOptions arrangement_;
  std::shared_ptr<const world::Renderer> renderer_;
};

}  // namespace fewgrasp::experiment_scenes
