#pragma once
/// @file Tasks of a world (which objects, which points, which scenes) and the rendering of
/// their examples; shared by the dataset generator and the experiment_scenes scene plugin.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fewgrasp/world/catalogue.h"
#include "fewgrasp/world/labels.h"
#include "fewgrasp/world/renderer.h"
#include "fewgrasp/world/scene.h"
#include "fewgrasp/world/world_config.h"

namespace fewgrasp::world {

/// What an example is for.
enum class ExampleRole { Support, Query, Training, HeldOut };
/// "support", "query", "training", "held_out".
std::string toString(ExampleRole role);

/// One planned example: its id, role and the seed its scene is drawn from.
struct ExamplePlan {
  std::string id;       ///< "s00", "q03", "e017"
  ExampleRole role = ExampleRole::Query;
  std::uint64_t seed = 0;
};

/// One planned task.
struct TaskPlan {
  std::string split;
  std::string id;                      ///< "task_003"
  std::array<std::size_t, 2> targets{};  ///< catalogue indices of o1, o2
  std::array<int, 2> points{};         ///< designated point of each
  Clutter clutter = Clutter::NonCluttered;
  bool noise = false;
  /// Share of examples rendered with the noise options (SplitConfig::look_variation).
  double look_variation = 0;
  /// Per-example camera pose variation (SplitConfig::camera_height_jitter_m, _tilt_jitter_deg).
  double camera_height_jitter_m = 0;
  double camera_tilt_jitter_deg = 0;
  QueryDistractors query_distractors = QueryDistractors::Any;
  /// Catalogue indices the task's scenes draw distractors from (the pool minus targets).
  std::vector<std::size_t> distractor_pool;
  /// Support examples first (their distractors define d_sup), then the others.
  std::vector<ExamplePlan> examples;
};

/// A world: its catalogue and every task of every split.
struct WorldPlan {
  WorldConfig config;
  std::shared_ptr<const Catalogue> catalogue;
  std::vector<TaskPlan> tasks;  ///< split by split in config order
  /// Builds the catalogue and plans tasks. Each target object of a pool is used at least
  /// once when the split has enough target slots; seeds come from Rng::fork so a task's
  /// scenes do not depend on how many tasks precede it.
  static WorldPlan make(const WorldConfig& config);
  /// Tasks of one split, in order.
  std::vector<const TaskPlan*> tasksOf(const std::string& split) const;
};

/// Labels of one object in a rendered example.
struct ObjectTruth {
  std::size_t scene_index = 0;
  std::string object_id;
  std::string family;
  int branch = -1;                        ///< 0 = o1, 1 = o2, -1 = distractor
  std::vector<ImageGrasp> grasps;         ///< every designated grasp
  std::vector<ImageGrasp> target_grasps;  ///< targets: the task point's grasps, demo first
  double visible_fraction = 0;
};

/// A rendered example with its scene and labels.
struct RenderedExample {
  std::string id;
  ExampleRole role = ExampleRole::Query;
  Clutter clutter = Clutter::NonCluttered;
  bool noise = false;
  bool own_camera = false;             ///< drawn through a varied camera (render.image.camera)
  Scene scene;
  RenderResult render;
  std::vector<ObjectTruth> objects;    ///< per scene object, scene order
};

/// Outcome of rendering a task; Incomplete means some example's targets could not be placed
/// visibly within the attempts (its slot is then missing from `examples`).
enum class TaskRenderStatus { Complete, Incomplete };

/// A task's rendered examples in plan order, and d_sup.
struct RenderedTask {
  TaskRenderStatus status = TaskRenderStatus::Complete;
  std::vector<RenderedExample> examples;
  std::vector<std::string> support_distractors;  ///< d_sup, sorted
};

/// Renders the examples of a task (support first, recording d_sup, then the rest).
/// Deterministic in the plan. `max_examples` < 0 renders all of them.
RenderedTask renderTask(const WorldPlan& world, const TaskPlan& task, const Renderer& renderer,
                        int max_examples = -1);
/// Labels of every object of a rendered scene (targets: scene objects 0 and 1 when present).
std::vector<ObjectTruth> labelScene(const Scene& scene, const RenderResult& render,
                                    const CameraModel& camera,
                                    const std::array<std::string, 2>& target_ids,
                                    const std::array<int, 2>& target_points);

}  // namespace fewgrasp::world
