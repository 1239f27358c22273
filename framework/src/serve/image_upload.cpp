#include "fewgrasp/serve/image_upload.h"

#include <opencv2/imgcodecs.hpp>

#include "fewgrasp/core/error.h"
#include "fewgrasp/dataset/support_set_writer.h"

namespace fewgrasp::serve {
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool isPng(const std::string& b) { return b.size() >= 8 && b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0; }
bool isJpeg(const std::string& b) { return b.size() >= 3 && b.compare(0, 3, "\xff\xd8\xff") == 0; }

std::string describe(const cv::Mat& m) {
  return std::to_string(m.cols) + "x" + std::to_string(m.rows) + ", " + std::to_string(m.channels()) + " channel(s) of " +
         (m.depth() == CV_8U ? "8" : m.depth() == CV_16U ? "16" : "other") + "-bit";
}

}  // namespace

UploadRole uploadRoleOf(const std::string& name) {
  const auto stemOk = [&](const std::string& tail) {
    return endsWith(name, tail) && dataset::isPlainIdentifier(name.substr(0, name.size() - tail.size()));
  };
  if (name == "camera.yaml") return UploadRole::Camera;
  if (stemOk("_rgb.png") || stemOk("_rgb.jpg")) return UploadRole::Rgb;
  if (stemOk("_depth.png")) return UploadRole::Depth;
  if (stemOk("_instances.png")) return UploadRole::Instances;
  throw InputError("upload '" + name + "' refused: expected camera.yaml, STEM_rgb.png, STEM_rgb.jpg, STEM_depth.png or STEM_instances.png "
                   "(STEM of letters, digits, '_', '-', '.')");
}

cv::Mat checkImageUpload(const std::string& bytes, const std::string& name, UploadRole role, const UploadLimits& limits) {
  if (bytes.size() > limits.max_bytes)
    throw InputError("upload '" + name + "' refused: " + std::to_string(bytes.size()) + " bytes; expected at most " +
                     std::to_string(limits.max_bytes));
  if (role == UploadRole::Camera) throw UsageError("checkImageUpload: camera.yaml is not an image");
  const bool jpeg_allowed = role == UploadRole::Rgb;
  if (!isPng(bytes) && !(jpeg_allowed && isJpeg(bytes)))
    throw InputError("upload '" + name + "' refused: not a " + std::string(jpeg_allowed ? "PNG or JPEG" : "PNG") +
                     " image (its first bytes do not say so)");
  const cv::Mat buf(1, int(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
  cv::Mat img;
  try {
    img = cv::imdecode(buf, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    img.release();
  }
  if (img.empty()) throw InputError("upload '" + name + "' refused: the image cannot be decoded (truncated or corrupt)");
  if (img.cols > limits.max_side_px || img.rows > limits.max_side_px)
    throw InputError("upload '" + name + "' refused: " + describe(img) + "; expected at most " + std::to_string(limits.max_side_px) +
                     " pixels a side");
  const bool ok = role == UploadRole::Rgb         ? img.type() == CV_8UC3
                  : role == UploadRole::Depth     ? img.type() == CV_16UC1
                                                  : img.type() == CV_8UC1;
  if (!ok)
    throw InputError("upload '" + name + "' refused: " + describe(img) + "; expected " +
                     (role == UploadRole::Rgb ? "8-bit with 3 channels (RGB)"
                      : role == UploadRole::Depth ? "16-bit with 1 channel (depth in millimetres)"
                                                  : "8-bit with 1 channel (instance map)"));
  return img;
}

}  // namespace fewgrasp::serve
