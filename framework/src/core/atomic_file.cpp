#include "fewgrasp/core/atomic_file.h"

#include <fstream>
#include <sstream>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "fewgrasp/core/error.h"
#include "fewgrasp/core/input_file.h"

namespace fs = std::filesystem;

namespace fewgrasp {

void writeFileAtomically(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  if (!path.parent_path().empty()) fs::create_directories(path.parent_path());
  // Keep the extension last: writers such as cv::imwrite pick the format from it.
  fs::path tmp = path;
  tmp.replace_filename("." + path.stem().string() + ".tmp" + std::to_string(::getpid()) +
                       path.extension().string());
  try {
    write(tmp);
    fs::rename(tmp, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

void writeTextAtomically(const fs::path& path, const std::string& text) {
  writeFileAtomically(path, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw Exception("cannot write " + path.string());
  });
}

void writePngAtomically(const fs::path& path, const cv::Mat& image) {
  cv::Mat out = image;
  if (image.channels() == 3) cv::cvtColor(image, out, cv::COLOR_RGB2BGR);
  else if (image.channels() == 4) cv::cvtColor(image, out, cv::COLOR_RGBA2BGRA);
  writeFileAtomically(path, [&](const fs::path& tmp) {
    if (!cv::imwrite(tmp.string(), out)) throw Exception("cannot write PNG " + path.string());
  });
}

// A regular file of at most kMaxTextFileBytes (core/input_file.h): FIFOs and huge files are
// refused before reading.
std::string readTextFile(const fs::path& path) {
  return readBoundedFile(path, kMaxTextFileBytes);
}

}  // namespace fewgrasp
