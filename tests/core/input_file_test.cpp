// Input files are read within bounds: only regular files, sizes capped, PNG sides checked
// before decoding; each refusal names the file and the bound.
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "fewgrasp/core/error.h"
#include "fewgrasp/core/input_file.h"

using namespace fewgrasp;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("fewgrasp_input_file_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(InputFile, RegularFileIsReadWhole) {
  const fs::path f = scratch("text.txt");
  std::ofstream(f) << "line 1\nline 2\n";
  EXPECT_EQ(readBoundedFile(f), "line 1\nline 2\n");
}

// Opening a FIFO for reading blocks until a writer comes: `fewgrasp run FIFO` hung.
TEST(InputFile, FifoIsRefusedBeforeItIsOpened) {
  const fs::path f = scratch("pipe.yaml");
  fs::remove(f);
  ASSERT_EQ(::mkfifo(f.c_str(), 0600), 0);
  const std::string e = errorOf([&] { readBoundedFile(f); });
  EXPECT_THAT(e, HasSubstr(f.string()));
  EXPECT_THAT(e, HasSubstr("FIFO"));
  EXPECT_THAT(e, HasSubstr("expected a regular file"));
  fs::remove(f);
}

TEST(InputFile, FolderAndMissingFileAreRefused) {
  EXPECT_THAT(errorOf([&] { readBoundedFile(fs::temp_directory_path()); }), HasSubstr("is a folder"));
  EXPECT_THAT(errorOf([&] { readBoundedFile("/nonexistent/x.yaml"); }), HasSubstr("cannot open file for reading (no such file)"));
}

TEST(InputFile, FileOverItsBoundIsRefusedWithSizeAndBound) {
  const fs::path f = scratch("big.txt");
  std::ofstream(f) << std::string(3u << 20, 'x');
  const std::string e = errorOf([&] { readBoundedFile(f, 2u << 20); });
  EXPECT_THAT(e, HasSubstr(std::to_string(3u << 20) + " bytes"));
  EXPECT_THAT(e, HasSubstr("at most 2 MiB"));
}

// A 60-byte file whose IHDR claims 100000 x 100000 pixels would make OpenCV allocate ~30 GB.
TEST(InputFile, PngClaimingAHugeImageIsRefusedBeforeDecoding) {
  const fs::path f = scratch("huge.png");
  cv::imwrite(f.string(), cv::Mat(4, 4, CV_8UC3, cv::Scalar(1, 2, 3)));
  {
    std::fstream io(f, std::ios::in | std::ios::out | std::ios::binary);
    const unsigned char side[4] = {0x00, 0x01, 0x86, 0xA0};  // 100000, big-endian
    io.seekp(16);
    io.write(reinterpret_cast<const char*>(side), 4);
    io.write(reinterpret_cast<const char*>(side), 4);
  }
  const std::string e = errorOf([&] { readPngBounded(f, cv::IMREAD_UNCHANGED); });
  EXPECT_THAT(e, HasSubstr("100000x100000"));
  EXPECT_THAT(e, HasSubstr("[1, 8192]"));
}

TEST(InputFile, SmallPngIsReadAndNonPngIsRefused) {
  const fs::path png = scratch("ok.png");
  cv::imwrite(png.string(), cv::Mat(3, 5, CV_8UC1, cv::Scalar(7)));
  const cv::Mat m = readPngBounded(png, cv::IMREAD_UNCHANGED);
  EXPECT_EQ(m.cols, 5);
  EXPECT_EQ(m.rows, 3);
  const fs::path txt = scratch("not.png");
  std::ofstream(txt) << "this is no PNG, but long enough for a header";
  EXPECT_THAT(errorOf([&] { readPngBounded(txt, cv::IMREAD_UNCHANGED); }), HasSubstr("not a PNG"));
}
