#pragma once
/// @file Converting the Cornell and Jacquard grasp data sets into the fewgrasp dataset format
/// (`fewgrasp dataset import`; docs/dataset-format.md, "Importing Cornell and Jacquard").
///
/// Both hold one object per scene with grasp rectangles, the setting of indiscriminate grasping:
/// each scene becomes one example whose object (instance 1, branch -1) carries the rectangles as
/// good grasps, in tasks without targets (`targets: []`), one task per object. GR-ConvNet trains
/// on them (`training.labels: good`) and the grid metric judges a best grasp against them.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "fewgrasp/core/grasp.h"

namespace fewgrasp::dataset {

enum class ImportFormat { Cornell, Jacquard };
/// "cornell" / "jacquard"; false for anything else.
bool parseImportFormat(const std::string& text, ImportFormat& format);

/// How to import.
struct ImportOptions {
  ImportFormat format = ImportFormat::Cornell;
  std::string name;                   ///< dataset name (default: the source folder's name)
  double test_fraction = 0.2;         ///< share of objects whose tasks go to test1 (pool test)
  double validation_fraction = 0.1;   ///< share of the other objects held out (train split's held_out)
  std::uint64_t seed = 0;             ///< seeds the object split
  /// Pinhole intrinsics in pixels; neither data set publishes them. Unset: Cornell's Kinect v1
  /// nominal focal length 525 px, Jacquard fx = fy = the image width; cx, cy the image centre.
  std::optional<double> fx, fy, cx, cy;
  bool jacquard_stereo_depth = false; ///< *_stereo_depth.tiff instead of *_perfect_depth.tiff
  double depth_unit_m = 1.0;          ///< metres per unit of a depth TIFF's values
};

/// What importDataset() did; every grasp not imported is counted by reason.
struct ImportSummary {
  std::size_t scenes = 0, objects = 0, train_tasks = 0, test_tasks = 0;
  std::size_t grasps = 0;             ///< imported (good grasps)
  std::size_t nan_rectangles = 0;     ///< Cornell rectangles with NaN corners (skipped as GR-ConvNet does)
  std::size_t negative_files = 0;     ///< Cornell cneg.txt files, not imported (the format has no negatives)
  std::size_t outside = 0, too_wide = 0, off_object = 0;  ///< grasps dropped: centre outside, width bound, off the mask
  std::string describe() const;       ///< one paragraph for the CLI
};

/// Converts the data set in `source` and writes it to `out` (new or empty), staged in a
/// temporary folder that is renamed into place only after `check` has accepted it. Throws
/// InputError naming the file (and line), the value and what was expected for a malformed file.
ImportSummary importDataset(const std::filesystem::path& source, const std::filesystem::path& out,
                            const ImportOptions& options);

/// Cornell grasp rectangles (pcdNNNNcpos.txt): four lines "x y" per rectangle, the first edge
/// p0 -> p1 along the fingers' closing direction (its length the opening), p1 -> p2 along a
/// finger. Rectangles with a NaN corner are skipped and counted in `nan_rectangles`.
std::vector<PlanarGrasp> readCornellRectangles(const std::filesystem::path& file, std::size_t* nan_rectangles);
/// Jacquard grasps (*_grasps.txt): lines "x;y;theta;opening;jaw" in pixels and degrees (theta
/// clockwise as a person sees the picture, hence negated here); the jaw size is not kept.
std::vector<PlanarGrasp> readJacquardGrasps(const std::filesystem::path& file);
/// Depth in metres (CV_32FC1, 0 = no point) of a Cornell point cloud (pcdNNNN.txt, PCD v.7
/// ASCII with fields x y z rgb index, millimetres): each point's distance from the cloud's
/// origin at pixel index (row = index / width), as GR-ConvNet's depth conversion does.
cv::Mat readCornellPointCloud(const std::filesystem::path& file, cv::Size size);

}  // namespace fewgrasp::dataset
