#pragma once
/// @file A contact sheet of examples with their labels drawn (paper Fig. 3 style).
#include <opencv2/core.hpp>
#include <vector>

#include "fewgrasp/dataset/dataset.h"

namespace fewgrasp::dataset {

/// Layout of the sheet.
struct ContactSheetOptions {
  int columns = 6;
  int tile_px = 224;         ///< each example is scaled to tile_px x tile_px
  bool all_objects = false;  ///< also draw distractors' designated grasps (grey)
  bool good_grasps = false;  ///< also draw every object's good grasps (green ticks)
};

/// Draws an example: a circle at each target's demonstrated point (o1 red, o2 blue), a line
/// for the 4-DoF grasp (closing direction, length = opening width) with finger bars, and p2
/// as a small filled disc joined to p1. With `good_grasps`, each good grasp is a green tick
/// through its centre along the closing direction, drawn first so the targets stay on top.
cv::Mat drawExample(const ExampleData& example, bool all_objects = false, bool good_grasps = false);
/// Tiles drawn examples into one RGB image with their ids written under each tile.
cv::Mat contactSheet(const std::vector<ExampleData>& examples, const ContactSheetOptions& options);

}  // namespace fewgrasp::dataset
