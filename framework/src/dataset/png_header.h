#pragma once
// Private: an image's size from its PNG header, so that a huge image is refused before it is
// decoded (a 30000 x 30000 RGB PNG of a few kilobytes decodes to 2.7 GB).
#include <filesystem>
#include <optional>

namespace fewgrasp::dataset::detail {

/// Width and height from the IHDR chunk; nullopt if the file cannot be read or is not a PNG.
struct PngSize {
  long long width = 0, height = 0;
};
std::optional<PngSize> readPngSize(const std::filesystem::path& file);

}  // namespace fewgrasp::dataset::detail
