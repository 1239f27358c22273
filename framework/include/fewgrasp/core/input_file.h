#pragma once
/// @file Reading input files within bounds: regular files only, sizes capped, PNG dimensions
/// checked before any pixel is decoded. Every reader of user files goes through these, so a
/// FIFO, a device, a 50 MB "pipeline" or a PNG header claiming a gigapixel image is one clear
/// error, in bounded time and memory, instead of a hang or an allocation until killed.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace fewgrasp {

/// Largest text input (URDF, CSV, labels, loss curves, dataset listings).
inline constexpr std::uintmax_t kMaxTextFileBytes = 64ull << 20;
/// Largest YAML document (pipelines, robot, world, training, dataset files; the shipped ones
/// are under 20 KB): yaml-cpp and the validation need about 0.7 s of CPU per MiB of dense YAML
/// on the 2-core VM (docs/RESULTS.md, issue 25), so a hostile file stays well inside 10 s.
inline constexpr std::uintmax_t kMaxYamlFileBytes = 1ull << 20;
/// Deepest nesting and most nodes of a YAML document, aliases counted each time they are
/// used (pipeline/yaml_config.h refuses more before anything walks the document).
inline constexpr int kMaxYamlDepth = 64;
inline constexpr std::size_t kMaxYamlNodes = 1000000;
/// Largest PNG file and image side (pixels) read from a dataset or a support set.
inline constexpr std::uintmax_t kMaxPngFileBytes = 256ull << 20;
inline constexpr int kMaxImageSidePx = 8192;

/// Throws InputError naming the file unless it exists, is a regular file (not a FIFO,
/// socket, device or folder: checked before opening, since opening a FIFO blocks) and holds
/// at most max_bytes. Returns its size.
std::uintmax_t requireRegularFile(const std::filesystem::path& path, std::uintmax_t max_bytes);

/// The whole file, after requireRegularFile; also refuses a file that grew past the bound
/// while it was read.
std::string readBoundedFile(const std::filesystem::path& path, std::uintmax_t max_bytes = kMaxTextFileBytes);

/// A PNG read with cv::imread(flags) after requireRegularFile and a check of the width and
/// height in its IHDR chunk (each 1..max_side); throws InputError naming the file otherwise.
cv::Mat readPngBounded(const std::filesystem::path& path, int flags, int max_side = kMaxImageSidePx);

}  // namespace fewgrasp
