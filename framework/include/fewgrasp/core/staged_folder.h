#pragma once
/// @file An output folder written under a temporary name beside its place and renamed into
/// place when complete: a killed run leaves the earlier folder as it was.
#include <filesystem>

namespace fewgrasp {

/// The folder of one run's outputs, staged as `<parent>/.<name>.partial-<pid>`.
///
/// Nothing is deleted behind the user's back: a folder already at the final place is replaced
/// only if it is empty, or (with Replace::EarlierRun) if it is the output of an earlier fewgrasp
/// run (it holds the marker file kMarker, or report.md and results.csv as runs wrote before the
/// marker existed); that earlier output is then kept as `<name>.previous`
/// and the log says so. A folder that is neither (user files, a pipeline's own folder) is never
/// touched: InputError. If the writer stops with an exception the staging folder is removed; if
/// it is killed, the staging folder is left (named as unfinished) and the final place is as it was;
/// the next StagedFolder for the same place removes it (with a warning) once no process with the
/// id in its name is running. (Process ids are those of this machine's, or container's, view: a
/// writer in another pid namespace sharing the folder would look dead.)
class StagedFolder {
 public:
  enum class Replace { OnlyEmpty, EarlierRun };
  /// Marks a folder as the output of a fewgrasp run (written into the staging folder with EarlierRun).
  static constexpr const char* kMarker = ".fewgrasp-output";

  /// Throws InputError if `final_path` could not be committed to with `replace` (checked again
  /// at commit); creates the staging folder.
  StagedFolder(std::filesystem::path final_path, Replace replace);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  /// Where to write now.
  const std::filesystem::path& path() const { return staging_; }
  /// Where the folder will be after commit().
  const std::filesystem::path& finalPath() const { return final_; }
  /// `file` under path() as it will be named under finalPath().
  std::filesystem::path finalName(const std::filesystem::path& file) const;
  /// Renames the staging folder into place (see the class comment).
  void commit();

  /// Throws InputError naming `final_path` and why it may not be replaced.
  static void requireReplaceable(const std::filesystem::path& final_path, Replace replace);

 private:
  std::filesystem::path final_, staging_;
  Replace replace_;
  bool committed_ = false;
};

}  // namespace fewgrasp
