// Netpbm grey images (PGM): binary P5 and plain P2, maxval 1..65535 (two bytes, big-endian, per
// binary sample above 255), as the Netpbm specification describes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mrpb {

struct PgmImage {
  int width = 0;
  int height = 0;
  int maxval = 255;
  std::vector<std::uint16_t> pixels;  // row-major, row 0 at the top of the image
};

// Throws mrpb::Error naming the file: bad magic, bad header field, bad maxval, truncated pixels.
PgmImage readPgm(const std::filesystem::path& path);

// A binary (P5, maxval 255) image; pixels row-major, row 0 at the top.
std::string encodePgm(int width, int height, const std::vector<std::uint8_t>& pixels,
                      const std::string& comment);

}  // namespace mrpb
