// Specifies which uploads are accepted: named as a frame's files, holding the right kind of image.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "fewgrasp/core/error.h"
#include "fewgrasp/serve/image_upload.h"

using fewgrasp::InputError;
using namespace fewgrasp::serve;

namespace {

std::string png(const cv::Mat& m) {
  std::vector<uchar> b;
  cv::imencode(".png", m, b);
  return std::string(b.begin(), b.end());
}

std::string refusal(const std::string& bytes, const std::string& name, UploadRole role, UploadLimits limits = {}) {
  try {
    checkImageUpload(bytes, name, role, limits);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ImageUpload, AColourPngIsAccepted) {
  const cv::Mat img = checkImageUpload(png(cv::Mat(4, 6, CV_8UC3, cv::Scalar(1, 2, 3))), "s00_rgb.png", UploadRole::Rgb);
  EXPECT_EQ(img.cols, 6);
}

TEST(ImageUpload, ATextFileIsNotAnImage) {
  const std::string why = refusal("hello, I am not a picture", "s00_rgb.png", UploadRole::Rgb);
  EXPECT_NE(why.find("s00_rgb.png"), std::string::npos) << why;
  EXPECT_NE(why.find("not a PNG or JPEG"), std::string::npos) << why;
}

TEST(ImageUpload, ATruncatedPngIsRefused) {
  const std::string whole = png(cv::Mat(40, 40, CV_8UC3, cv::Scalar(9, 9, 9)));
  EXPECT_NE(refusal(whole.substr(0, 40), "s00_rgb.png", UploadRole::Rgb).find("cannot be decoded"), std::string::npos);
}

TEST(ImageUpload, DepthMustBeSixteenBitOneChannel) {
  const std::string why = refusal(png(cv::Mat(4, 4, CV_8UC1, cv::Scalar(5))), "s00_depth.png", UploadRole::Depth);
  EXPECT_NE(why.find("expected 16-bit with 1 channel"), std::string::npos) << why;
  EXPECT_EQ(refusal(png(cv::Mat(4, 4, CV_16UC1, cv::Scalar(500))), "s00_depth.png", UploadRole::Depth), "");
}

TEST(ImageUpload, ABodyOverTheLimitIsRefusedBeforeDecoding) {
  UploadLimits limits;
  limits.max_bytes = 100;
  const std::string why = refusal(std::string(101, '\0'), "s00_rgb.png", UploadRole::Rgb, limits);
  EXPECT_NE(why.find("101 bytes; expected at most 100"), std::string::npos) << why;
}

TEST(ImageUpload, AnImageLargerThanTheSideLimitIsRefused) {
  UploadLimits limits;
  limits.max_side_px = 8;
  EXPECT_NE(refusal(png(cv::Mat(4, 9, CV_8UC3)), "s00_rgb.png", UploadRole::Rgb, limits).find("at most 8 pixels"), std::string::npos);
}

TEST(ImageUpload, OnlyAFramesFileNamesAreAccepted) {
  EXPECT_EQ(uploadRoleOf("s00_rgb.jpg"), UploadRole::Rgb);
  EXPECT_EQ(uploadRoleOf("camera.yaml"), UploadRole::Camera);
  EXPECT_THROW(uploadRoleOf("notes.txt"), InputError);
  EXPECT_THROW(uploadRoleOf("../s00_rgb.png"), InputError);
  EXPECT_THROW(uploadRoleOf("_rgb.png"), InputError);
}
