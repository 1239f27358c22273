#pragma once
/// @file Checking a file a browser uploads before anything is written: type, size, content.
#include <cstddef>
#include <string>

#include <opencv2/core.hpp>

namespace fewgrasp::serve {

/// What an upload may be named as in a recording folder, and so which image it must hold.
enum class UploadRole {
  Rgb,        ///< `<stem>_rgb.png|.jpg`: 8-bit colour
  Depth,      ///< `<stem>_depth.png`: 16-bit, one channel, millimetres
  Instances,  ///< `<stem>_instances.png`: 8-bit, one channel
  Camera,     ///< `camera.yaml`: the camera of the recording
};

/// The role of a file name; throws InputError naming the file and the accepted names.
UploadRole uploadRoleOf(const std::string& file_name);

/// Limits on one upload.
struct UploadLimits {
  std::size_t max_bytes = 32u << 20;  ///< larger bodies are refused before decoding
  int max_side_px = 4096;             ///< image width and height
};

/// Decodes an uploaded image and checks it fits `role` (magic bytes PNG or JPEG, decodes, size
/// within the limits, 8-bit colour / 16-bit or 8-bit one channel). Throws InputError naming
/// `file_name`, what it holds and what was expected. Returns the decoded image (OpenCV's
/// channel order, as read by IMREAD_UNCHANGED).
cv::Mat checkImageUpload(const std::string& bytes, const std::string& file_name, UploadRole role,
                         const UploadLimits& limits = {});

}  // namespace fewgrasp::serve
