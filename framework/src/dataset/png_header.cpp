#include "png_header.h"

#include <array>
#include <cstring>
#include <fstream>

namespace fewgrasp::dataset::detail {

std::optional<PngSize> readPngSize(const std::filesystem::path& file) {
  // Signature (8 bytes), then the first chunk: length (4), type "IHDR" (4), width (4), height (4),
  // big-endian (PNG specification, section 11.2.2).
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::array<unsigned char, 24> b{};
  std::ifstream in(file, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(b.data()), std::streamsize(b.size()))) return std::nullopt;
  if (std::memcmp(b.data(), kSignature, 8) != 0 || std::memcmp(b.data() + 12, "IHDR", 4) != 0) return std::nullopt;
  auto be32 = [&](std::size_t at) {
    return (std::uint32_t(b[at]) << 24) | (std::uint32_t(b[at + 1]) << 16) | (std::uint32_t(b[at + 2]) << 8) | b[at + 3];
  };
  return PngSize{be32(16), be32(20)};
}

}  // namespace fewgrasp::dataset::detail
