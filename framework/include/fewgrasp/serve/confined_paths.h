#pragma once
/// @file The folders `fewgrasp serve` may read and the one it may write, and the checks that
/// keep every path a browser names inside them.
#include <filesystem>
#include <string>
#include <vector>

namespace fewgrasp::serve {

/// Read roots (the `--data` folders, plus the output folder) and the write root (`--out`).
///
/// A browser names a file as (root index, relative path). The relative path is refused when it
/// is absolute or holds a `..` component, or when, symlinks followed, it leads
/// outside its root (a symlink inside a data folder that points elsewhere is refused, not
/// followed). Every refusal is an InputError naming the path and why. Immutable after
/// construction; safe to use from several request threads.
class ConfinedPaths {
 public:
  /// Canonicalises every root; throws InputError naming a root that does not exist or is not
  /// a folder. `write_root` is created if absent and becomes the last read root.
  ConfinedPaths(const std::vector<std::filesystem::path>& read_roots, const std::filesystem::path& write_root);

  /// Canonical read roots; the write root is the last one.
  const std::vector<std::filesystem::path>& readRoots() const { return read_roots_; }
  const std::filesystem::path& writeRoot() const { return write_root_; }

  /// The existing file or folder `relative` under read root `root` (canonical).
  std::filesystem::path resolveForReading(std::size_t root, const std::string& relative) const;
  /// A path under the write root for something new: `relative` obeys the rules above, its
  /// parent, where it already exists, lies inside the write root, and it is not itself a
  /// symlink. The path need not exist.
  std::filesystem::path resolveForWriting(const std::string& relative) const;

  /// True if `path` (canonical) is `root` or lies below it.
  static bool isInside(const std::filesystem::path& path, const std::filesystem::path& root);

 private:
  std::vector<std::filesystem::path> read_roots_;
  std::filesystem::path write_root_;
};

}  // namespace fewgrasp::serve
