#pragma once
/// @file Writing a synthetic dataset folder from a world config (`fewgrasp dataset generate`).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "fewgrasp/dataset/dataset.h"
#include "fewgrasp/execution/good_grasps.h"
#include "fewgrasp/world/task_plan.h"

namespace fewgrasp::dataset {

/// What generate() did.
struct GenerationSummary {
  std::size_t tasks = 0;
  std::size_t examples = 0;
  std::size_t incomplete_tasks = 0;  ///< tasks with a missing example (see the log)
  double seconds = 0;
};

/// Renders every task of `config` and writes the dataset into `out` (created; it must be
/// empty or absent, else InputError). Every file is written atomically; the same config and
/// seed give byte-identical files. Shows Progress with ETA when `progress` is true.
GenerationSummary generate(const world::WorldConfig& config, const std::filesystem::path& out,
                           bool progress = true);

/// Converts a rendered example to the in-memory label form (masks from the instance map).
/// With `good`, each object's good grasps (execution/good_grasps.h) that the picture shows
/// are labelled too.
ExampleData toExampleData(const world::RenderedExample& example, execution::GoodGraspCache* good = nullptr);

/// Writes one example's files (rgb, depth, instances, label, and good grasps when it has any) as `stem`_*.
/// Used by generate() and by recorders of real data.
Example writeExample(const ExampleData& example, const std::filesystem::path& folder,
                     const std::string& stem, int png_compression = 1);

}  // namespace fewgrasp::dataset
