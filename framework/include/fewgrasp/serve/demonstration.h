#pragma once
/// @file A person's clicks on frames of a recording, turned into a support set to write.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "fewgrasp/dataset/support_set_writer.h"
#include "fewgrasp/serve/recording.h"

namespace fewgrasp::serve {

/// One demonstrated grasp as the page shows it: centre, closing angle and opening in pixels.
struct ClickedGrasp {
  double x = 0, y = 0;
  double angle_deg = 0;   ///< closing direction, [0, 180), counter-clockwise from +u
  double width_px = 0;
  std::optional<Eigen::Vector2d> p2;  ///< second point, where the task needs one
};

/// The grasps of o1 and o2 on one frame.
struct ShotClicks {
  std::string stem;
  std::array<ClickedGrasp, 2> targets;
};

/// What the person says about a target object.
struct TargetObject {
  std::string object_id;
  std::string family;
  std::string part = "demonstrated";  ///< part name written into the label
  int point = 0;                      ///< designated point index
};

/// A whole demonstration: the targets, then one ShotClicks per support frame, in order.
struct Demonstration {
  std::string name;                    ///< becomes the dataset folder's name and dataset.yaml `name`
  std::string split = "test1";
  dataset::Clutter clutter = dataset::Clutter::NonCluttered;
  std::array<TargetObject, 2> targets;
  std::vector<ShotClicks> shots;
};

/// The mask of the object under pixel `p`: the instance map's object there (or at one of its 8
/// neighbours) when `instances` is given, else the region connected to `p` in which depth
/// changes by less than 4 mm from pixel to pixel, kept within `radius_px` of `p` (a depth
/// region on a table can run on into the table where an object's side meets it). Empty when
/// `p` is outside the image, has no depth reading, or lies on the background of the instance map.
cv::Mat objectMaskAt(const RgbdImage& image, const cv::Mat& instances, cv::Point2d p, double radius_px);

/// The support set to write for `demo` on `recording`: each shot's frame with o1 and o2
/// labelled (instances 1 and 2, masks from objectMaskAt). Throws InputError naming the frame,
/// the target and the problem (no such frame, a grasp outside the image or off any object, o1
/// and o2 on one object, fewer than one shot).
dataset::SupportDatasetSpec supportSpecOf(const Demonstration& demo, const Recording& recording);

}  // namespace fewgrasp::serve
