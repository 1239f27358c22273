#pragma once
/// @file Demonstrations that specify a task: images with the grasps a person showed.
#include <optional>
#include <string>
#include <vector>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/rgbd_image.h"

namespace fewgrasp {

/// One demonstrated grasp of one target object in one image.
struct DemonstratedGrasp {
  PlanarGrasp grasp;
  /// false when the demonstration gives only the location (angle and width unknown).
  bool pose_known = true;
  /// Optional CV_8UC1 mask of the object (non-zero on the object).
  cv::Mat mask;
  /// Optional second point p2 (e.g. a bottle's head) for two-point tasks.
  std::optional<Eigen::Vector2d> second_point_px;
};

/// One support image with a demonstration for each target branch (o1, o2); a branch without
/// a target in this image holds std::nullopt.
struct SupportExample {
  RgbdImage image;
  std::vector<std::optional<DemonstratedGrasp>> targets;
};

/// The k shots that define an instance-grasping task.
struct SupportSet {
  std::string task_id;
  std::vector<SupportExample> examples;
  /// Number of branches (the largest targets.size()).
  int branches() const;
  /// Throws UsageError when empty or when examples disagree on the branch count.
  void validate() const;
};

}  // namespace fewgrasp
