#pragma once
/// @file Writing output files so that a crash never leaves one half-written.
#include <filesystem>
#include <functional>
#include <string>

#include <opencv2/core.hpp>

namespace fewgrasp {

/// Calls write(tmp) with a temporary path beside `path`, then renames it onto `path`.
/// Parent folders are created. If write throws, the temporary file is removed and the
/// exception propagates; `path` is untouched.
void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path& tmp)>& write);
/// Text file written atomically.
void writeTextAtomically(const std::filesystem::path& path, const std::string& text);
/// PNG written atomically (8-bit 1/3/4 channels or 16-bit 1 channel). Colour images are
/// given in R-G-B order, as everywhere in fewgrasp.
void writePngAtomically(const std::filesystem::path& path, const cv::Mat& image);
/// Reads a whole text file; throws InputError naming the file if it cannot be read.
std::string readTextFile(const std::filesystem::path& path);

}  // namespace fewgrasp
