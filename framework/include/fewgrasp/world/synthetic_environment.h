#pragma once
/// @file An Environment over a live world::Scene: executors (grasp physics, issue 7) may
/// dynamic_cast an Environment to this class and change the scene, then observe again.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "fewgrasp/scene/environment.h"
#include "fewgrasp/world/renderer.h"
#include "fewgrasp/world/task_plan.h"

namespace fewgrasp::world {

/// One task of an episode: its rendered demonstrations and its (o1, o2) targets.
struct SceneTask {
  std::vector<RenderedExample> support;  ///< support examples, labelled for these targets
  std::array<std::string, 2> target_ids;  ///< object ids of o1 and o2 ("" when absent)
  std::array<int, 2> target_points{};     ///< designated point of each
};

/// One episode of a synthetic task: the current scene, its renderer and the demonstrations.
/// An episode may hold several tasks over one scene, taken in order (pick and place 2).
class SyntheticEnvironment : public Environment {
 public:
  /// `support` are the task's rendered support examples; `scene` is the episode's starting
  /// scene; targets are given by object id and designated point.
  SyntheticEnvironment(std::string id, std::shared_ptr<const Renderer> renderer,
                       std::vector<RenderedExample> support, Scene scene,
                       std::array<std::string, 2> target_ids, std::array<int, 2> target_points,
                       NoiseOptions noise, std::uint64_t noise_seed);
  /// Several tasks over one scene, in the order they are to be done; the first is current.
  /// Throws UsageError when `tasks` is empty.
  SyntheticEnvironment(std::string id, std::shared_ptr<const Renderer> renderer, std::vector<SceneTask> tasks,
                       Scene scene, NoiseOptions noise, std::uint64_t noise_seed);

  std::string id() const override { return id_; }
  /// Renders the current scene (noise drawn afresh from the episode's stream each call).
  RgbdImage observe() override;
  SupportSet support(int shots) override;
  /// Truth of the targets still in the scene, for the current scene state.
  std::vector<TargetTruth> truth() const override;
  int sequenceLength() const override { return int(tasks_.size()); }
  void selectInSequence(int i) override;

  /// The live scene; change it (remove a lifted object, move one) and observe() again.
  Scene& scene() { return scene_; }
  const Scene& scene() const { return scene_; }
  const Renderer& renderer() const { return *renderer_; }
  const CameraModel& camera() const { return renderer_->camera(); }
  /// Object ids of the current task's o1 and o2 (stable even after scene objects are removed).
  const std::array<std::string, 2>& targetIds() const { return task().target_ids; }
  /// Scene index of a branch's target, or -1 if it is no longer on the table.
  int targetIndex(int branch) const;
  /// Labels of every object in the current scene.
  std::vector<ObjectTruth> objectTruth() const;

 private:
  std::string id_;
  std::shared_ptr<const Renderer> renderer_;
  const SceneTask& task() const { return tasks_[current_]; }

  std::vector<SceneTask> tasks_;
  std::size_t current_ = 0;
  Scene scene_;
  NoiseOptions noise_;
  Rng noise_rng_;
};

}  // namespace fewgrasp::world
