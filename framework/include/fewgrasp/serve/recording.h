#pragma once
/// @file An RGB-D recording as `fewgrasp serve` opens it: a folder of frames and one camera.
///
/// A recording folder holds frames `<stem>_rgb.png` (or `.jpg`) with `<stem>_depth.png`
/// (16-bit millimetres, registered to the colour image) and optionally `<stem>_instances.png`
/// and `<stem>_label.yaml`, in the dataset format's file names (docs/dataset-format.md). Its
/// camera is `camera.yaml` in the folder (the `camera:` map of dataset.yaml), or, for a task
/// folder of a dataset, the dataset's camera (`../../dataset.yaml`).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fewgrasp/core/camera.h"
#include "fewgrasp/core/rgbd_image.h"
#include "fewgrasp/dataset/dataset.h"

namespace fewgrasp::serve {

/// One frame's files (those that exist).
struct RecordingFrame {
  std::string stem;
  std::filesystem::path rgb, depth;
  std::optional<std::filesystem::path> instances, label;
};

/// Reads the camera file: a map with key `camera` holding width, height, fx, fy, cx, cy and
/// robot_from_camera (3 rows of 4 numbers). Throws InputError naming the file, line and key.
CameraModel readCameraFile(const std::filesystem::path& file);
/// The same from text (an upload), reported as coming from `file`.
CameraModel parseCamera(const std::string& text, const std::filesystem::path& file);

/// A recording folder, opened (files listed, camera read; no images read).
class Recording {
 public:
  /// Throws InputError naming the folder if it has no camera (camera.yaml or ../../dataset.yaml)
  /// or no frame with both colour and depth.
  static Recording open(const std::filesystem::path& folder);

  const std::filesystem::path& folder() const { return folder_; }
  const CameraModel& camera() const { return camera_; }
  /// True when the folder is a task folder of a dataset (labels name the objects).
  bool inDataset() const { return in_dataset_; }
  const std::vector<RecordingFrame>& frames() const { return frames_; }
  /// Frame by stem; throws InputError naming the stem and folder if absent.
  const RecordingFrame& frame(const std::string& stem) const;

  /// Colour (R-G-B) and depth (metres) of a frame; throws InputError naming the file if it
  /// cannot be read or its size differs from the camera's.
  RgbdImage image(const std::string& stem) const;
  /// The frame's instance map (CV_8UC1), or an empty Mat when it has none.
  cv::Mat instances(const std::string& stem) const;
  /// The frame as a labelled dataset example, when it has a label and an instance map and the
  /// folder lies in a dataset; nullopt otherwise.
  std::optional<dataset::ExampleData> labelled(const std::string& stem) const;

 private:
  std::filesystem::path folder_;
  CameraModel camera_;
  bool in_dataset_ = false;
  std::vector<RecordingFrame> frames_;
};

}  // namespace fewgrasp::serve
