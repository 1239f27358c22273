#include "fewgrasp/core/input_file.h"

#include <array>
#include <fstream>
#include <iterator>
#include <system_error>

#include <opencv2/imgcodecs.hpp>

#include "fewgrasp/core/error.h"

namespace fs = std::filesystem;

namespace fewgrasp {
namespace {

std::string mib(std::uintmax_t bytes) {
  return std::to_string(bytes >> 20) + " MiB";
}

const char* kindOf(fs::file_type t) {
  switch (t) {
    case fs::file_type::directory: return "a folder";
    case fs::file_type::fifo: return "a FIFO (named pipe)";
    case fs::file_type::socket: return "a socket";
    case fs::file_type::block: return "a block device";
    case fs::file_type::character: return "a character device";
    default: return "not a regular file";
  }
}

}  // namespace

std::uintmax_t requireRegularFile(const fs::path& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);  // follows symlinks: a link to a FIFO is a FIFO
  if (ec || st.type() == fs::file_type::not_found)
    throw InputError(path.string() + ": cannot open file for reading (no such file)");
  if (st.type() != fs::file_type::regular)
    throw InputError(path.string() + ": is " + kindOf(st.type()) + "; expected a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path.string() + ": cannot read its size: " + ec.message());
  if (size > max_bytes)
    throw InputError(path.string() + ": " + std::to_string(size) + " bytes; expected at most " + mib(max_bytes) +
                     " for this kind of file");
  return size;
}

std::string readBoundedFile(const fs::path& path, std::uintmax_t max_bytes) {
  requireRegularFile(path, max_bytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open file for reading");
  std::string text;
  std::array<char, 1 << 16> buffer;
  while (in) {
    in.read(buffer.data(), std::streamsize(buffer.size()));
    text.append(buffer.data(), std::size_t(in.gcount()));
    if (text.size() > max_bytes)
      throw InputError(path.string() + ": grew past " + mib(max_bytes) + " while it was read");
  }
  return text;
}

cv::Mat readPngBounded(const fs::path& path, int flags, int max_side) {
  requireRegularFile(path, kMaxPngFileBytes);
  // PNG: 8-byte signature, then the IHDR chunk (length, "IHDR", width, height big-endian).
  std::array<unsigned char, 24> head{};
  {
    std::ifstream in(path, std::ios::binary);
    in.read(reinterpret_cast<char*>(head.data()), std::streamsize(head.size()));
    if (in.gcount() != std::streamsize(head.size()))
      throw InputError(path.string() + ": too short for a PNG");
  }
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!std::equal(kSignature, kSignature + 8, head.begin()) || !std::equal(head.begin() + 12, head.begin() + 16, "IHDR"))
    throw InputError(path.string() + ": not a PNG (no PNG signature and IHDR chunk)");
  auto be32 = [&](std::size_t at) {
    return (std::uint32_t(head[at]) << 24) | (std::uint32_t(head[at + 1]) << 16) | (std::uint32_t(head[at + 2]) << 8) |
           std::uint32_t(head[at + 3]);
  };
  const std::uint32_t w = be32(16), h = be32(20);
  if (w < 1 || h < 1 || w > std::uint32_t(max_side) || h > std::uint32_t(max_side))
    throw InputError(path.string() + ": PNG of " + std::to_string(w) + "x" + std::to_string(h) +
                     " pixels; expected each side in [1, " + std::to_string(max_side) + "]");
  cv::Mat m = cv::imread(path.string(), flags);
  if (m.empty()) throw InputError(path.string() + ": cannot read the image (not a PNG or damaged)");
  return m;
}

}  // namespace fewgrasp
