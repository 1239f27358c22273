#pragma once
/// @file Reading an instance-grasping dataset folder (format in docs/dataset-format.md).
///
/// A dataset holds splits of tasks. A task is two target objects o1 (branch 0) and o2
/// (branch 1), each with one fixed designated grasping point, shown in many scenes (examples).
///
///   split    tasks   per task                                    paper
///   train    90      41 examples: training (39) + held_out (2)   §IV-A Training Set
///   test1    30      5 support + 6 query                         Test Set 1 (d not in d_sup allowed)
///   test2    30      5 support + 6 query                         Test Set 2 (all d in d_sup)
///   noise    3       5 support + 6 query, environmental noise    Table I "noise"
///
/// For train tasks, `support` is the first 5 of `training` and `query` is `held_out`, so every
/// split can be evaluated the same way (the paper's "Trained" column evaluates train tasks on
/// their 2 held-out examples).
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fewgrasp/core/camera.h"
#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/rgbd_image.h"
#include "fewgrasp/core/support_set.h"
#include "fewgrasp/world/clutter.h"

namespace fewgrasp::dataset {

/// The format version this code reads and writes (dataset.yaml: format_version).
inline constexpr int kFormatVersion = 1;

/// The split names in their canonical order: the seen families' train, test1, test2, noise,
/// then the held-out families' val_unseen, test1_unseen, test2_unseen (docs/dataset-format.md).
inline const std::array<const char*, 7> kSplits = {"train", "test1", "test2", "noise",
                                                   "val_unseen", "test1_unseen", "test2_unseen"};

/// How crowded a scene is (paper §IV-A): NonCluttered (N), Cluttered (C), Dense (D).
/// toString / parseClutter come with it (fewgrasp/world/clutter.h).
using world::Clutter;
using world::parseClutter;
using world::toString;

/// One designated grasp of an object in an image.
struct GraspLabel {
  PlanarGrasp grasp;          ///< pixels; angle = closing direction, image convention
  std::string part;           ///< the part it lies on ("handle", "cork", ...)
  int point = 0;              ///< index of the designated point in the object's definition
  /// Second point p2 (e.g. a bottle's head) for two-point tasks, when the point defines one.
  std::optional<Eigen::Vector2d> second_point_px;
};

/// Everything labelled about one object of a scene.
struct ObjectLabel {
  std::string object_id;      ///< instance id, unique in the dataset ("hammer_007")
  std::string family;         ///< "hammer", "bottle", ...
  int branch = -1;            ///< 0 = o1, 1 = o2, -1 = distractor
  int instance = 0;           ///< value of this object in the instance map (1..255)
  /// Every designated grasp of this object (all points; a rotationally symmetric part lists
  /// several equivalent angles). Indiscriminate learners (GR-ConvNet) train on these.
  std::vector<GraspLabel> grasps;
  /// Every grasp the world's outcome model holds on this object alone (sampled over the whole
  /// object, centre visible; point = -1): the indiscriminate label set. Empty in datasets
  /// recorded without it (the key is optional).
  std::vector<GraspLabel> good_grasps;
  /// Targets only: the grasps at the task's designated point that count as correct; the
  /// first one is the grasp a person demonstrates. Empty for distractors.
  std::vector<GraspLabel> target_grasps;
  cv::Mat mask;               ///< CV_8UC1, 255 on the visible part of the object
  double visible_fraction = 1.0;  ///< visible area / unoccluded area
};

/// An example loaded into memory: the RGB-D image and every label.
struct ExampleData {
  std::string id;
  Clutter clutter = Clutter::NonCluttered;
  bool noise = false;
  /// This example's own camera pose, where it differs from the dataset's (training data drawn
  /// with camera jitter): label key `robot_from_camera`; load() puts it into image.camera.
  std::optional<Eigen::Isometry3d> robot_from_camera;
  RgbdImage image;
  /// Every object in the scene (targets and distractors), in instance-map order.
  std::vector<ObjectLabel> objects;

  /// The object of a branch (0 = o1, 1 = o2), or nullptr if that target is absent.
  const ObjectLabel* target(int branch) const;
  ObjectLabel* target(int branch);
  /// Ids of the objects that are not targets.
  std::vector<std::string> distractorIds() const;
  /// The demonstration for a branch as fewgrasp's core type (grasp, mask, p2), or nullopt.
  std::optional<DemonstratedGrasp> demonstration(int branch) const;
  /// This example as one support shot with both branches (image copied by reference).
  SupportExample toSupportExample() const;
};

/// One example on disk: its files; load() reads and checks them.
struct Example {
  std::string id;                   ///< "train/task_003/e017"
  std::filesystem::path rgb;        ///< 8-bit RGB PNG
  std::filesystem::path depth;      ///< 16-bit PNG, millimetres, 0 = no reading
  std::filesystem::path instances;  ///< 8-bit PNG, object instance index per pixel, 0 = table
  std::filesystem::path label;      ///< YAML label file
  std::filesystem::path good_grasps;  ///< CSV of the objects' good grasps; optional (absent = none recorded)
  /// Reads images and labels; throws InputError naming the file (and line) on any problem.
  /// `camera` is the dataset's camera.
  ExampleData load(const CameraModel& camera) const;
};

/// One instance-grasping task.
struct Task {
  std::string id;                      ///< "task_003", unique within its split
  std::string split;
  std::array<std::string, 2> targets;  ///< object ids of o1, o2
  std::array<int, 2> target_points{};  ///< designated point index used for o1, o2
  Clutter clutter = Clutter::NonCluttered;
  bool noise = false;                  ///< environmental noise (shadows, depth noise, ...)
  /// d_sup: the distractor ids that appear in the support examples.
  std::vector<std::string> support_distractors;
  std::vector<Example> support;        ///< demonstrations (5); train: first 5 of `training`
  std::vector<Example> query;          ///< evaluation queries; train: `held_out`
  std::vector<Example> training;       ///< train only: examples for meta-training (39)
  std::vector<Example> held_out;       ///< train only: the 2 examples left for testing
  /// The first `shots` support examples loaded as a core SupportSet (both branches).
  /// Throws UsageError if shots is not in [1, support.size()].
  SupportSet supportSet(int shots, const CameraModel& camera) const;
};

/// One object of the catalogue (objects.yaml).
struct ObjectInfo {
  std::string id;
  std::string family;
  std::string pool;   ///< "train" or "test": which tasks may use it
};

/// Header of a dataset (dataset.yaml).
struct DatasetInfo {
  int format_version = kFormatVersion;
  std::string name;
  std::uint64_t seed = 0;
  std::string generator;   ///< what wrote it ("fewgrasp dataset generate 0.1.0", "recorded")
  CameraModel camera;
};

/// A dataset folder opened for reading. Opening reads the index files (dataset.yaml,
/// objects.yaml, every task.yaml) but no images; Example::load reads one example.
class Dataset {
 public:
  /// Throws InputError naming the file, line, key and value for any problem in the index.
  static Dataset open(const std::filesystem::path& dir);

  const std::filesystem::path& root() const { return root_; }
  const DatasetInfo& info() const { return info_; }
  const CameraModel& camera() const { return info_.camera; }
  /// Split names present, in canonical order.
  std::vector<std::string> splits() const;
  bool hasSplit(const std::string& split) const;
  /// Tasks of a split; throws UsageError naming the existing splits if unknown.
  const std::vector<Task>& tasks(const std::string& split) const;
  /// One task by id; throws UsageError if absent.
  const Task& task(const std::string& split, const std::string& id) const;
  const std::vector<ObjectInfo>& objects() const { return objects_; }
  /// Catalogue entry by id, or nullptr.
  const ObjectInfo* object(const std::string& id) const;

 private:
  std::filesystem::path root_;
  DatasetInfo info_;
  std::vector<ObjectInfo> objects_;
  std::map<std::string, std::vector<Task>> splits_;
};

}  // namespace fewgrasp::dataset
