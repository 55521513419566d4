#include "pgm.hpp"

#include <cctype>
#include <fstream>
#include <limits>
#include <sstream>

#include "mrpb/error.hpp"
#include "mrpb/input_limits.hpp"

namespace mrpb {
namespace {

// A plain PGM of the largest size allowed, with 16-bit values and some comments, fits in this.
constexpr std::uintmax_t kMaxFileBytes = 16 * limits::kMaxGridCells;

// Refused before reading when the file's size is known, and while reading where it is not.
std::string readWholeFile(const std::filesystem::path& path) {
  const auto beyondLimit = [&](const std::string& size) {
    return Error(path.string() + ": image file of " + size + " bytes, beyond the limit of " +
                 std::to_string(kMaxFileBytes) + " (docs/input-limits.md)");
  };
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxFileBytes) throw beyondLimit(std::to_string(size));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open the image file");
  // In blocks, not a character at a time: a map is a few hundred kB to MBs.
  std::string bytes;
  if (!ec) bytes.reserve(static_cast<std::size_t>(size));
  char block[1 << 16];
  while (in.read(block, sizeof block) || in.gcount() > 0) {
    bytes.append(block, static_cast<std::size_t>(in.gcount()));
    if (bytes.size() > kMaxFileBytes)
      throw beyondLimit("more than " + std::to_string(bytes.size()));
  }
  return bytes;
}

// Reads the whitespace- and comment-separated decimal numbers of a PGM header or plain raster.
class PgmScanner {
 public:
  PgmScanner(const std::string& bytes, const std::filesystem::path& path)
      : bytes_(bytes), path_(path) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(path_.string() + ": " + what);
  }

  void skipSpaceAndComments() {
    while (pos_ < bytes_.size()) {
      const char ch = bytes_[pos_];
      if (ch == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(ch)) != 0) {
        ++pos_;
      } else {
        return;
      }
    }
  }

  // Returns -1 at the end of the data; fails on anything that is not a decimal number.
  long number(const char* what) {
    skipSpaceAndComments();
    if (pos_ >= bytes_.size()) return -1;
    long value = 0;
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_])) != 0) {
      value = value * 10 + (bytes_[pos_] - '0');
      if (value > std::numeric_limits<int>::max()) fail(std::string("PGM ") + what + " too large");
      ++pos_;
    }
    if (pos_ == start) fail(std::string("bad PGM header: expected a number for the ") + what);
    return value;
  }

  long headerNumber(const char* what, long min, long max) {
    const long v = number(what);
    if (v < 0) fail(std::string("truncated PGM header: missing the ") + what);
    if (v < min || v > max) {
      fail(std::string("bad PGM ") + what + " " + std::to_string(v) + ": expected " +
           std::to_string(min) + ".." + std::to_string(max));
    }
    return v;
  }

  std::size_t pos() const { return pos_; }
  void advance(std::size_t n) { pos_ += n; }

 private:
  const std::string& bytes_;
  const std::filesystem::path& path_;
  std::size_t pos_ = 0;
};

std::size_t pixelCount(const PgmImage& img) {
  return static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
}

std::string dimensions(const PgmImage& img) {
  return std::to_string(img.width) + " x " + std::to_string(img.height);
}

// The header's size against the limits, before anything of that size exists.
void checkSize(PgmScanner& scan, const PgmImage& img) {
  if (pixelCount(img) > limits::kMaxGridCells) {
    scan.fail("PGM of " + dimensions(img) + " pixels: beyond the limit of " +
              std::to_string(limits::kMaxGridCells) + " cells (docs/input-limits.md)");
  }
}

void readBinaryRaster(const std::string& bytes, PgmScanner& scan, PgmImage& img) {
  // Exactly one whitespace character separates maxval from the raster.
  if (scan.pos() >= bytes.size() ||
      std::isspace(static_cast<unsigned char>(bytes[scan.pos()])) == 0) {
    scan.fail("bad PGM header: expected one whitespace character after maxval");
  }
  scan.advance(1);
  const std::size_t sample_bytes = img.maxval > 255 ? 2 : 1;
  const std::size_t needed = pixelCount(img) * sample_bytes;
  const std::size_t available = bytes.size() - scan.pos();
  if (available < needed) {
    scan.fail("truncated PGM pixel data: expected " + std::to_string(needed) + " bytes, found " +
              std::to_string(available) + " (" + dimensions(img) + " pixels)");
  }
  img.pixels.resize(pixelCount(img));
  const auto* raster = reinterpret_cast<const unsigned char*>(bytes.data() + scan.pos());
  for (std::size_t i = 0; i < img.pixels.size(); ++i) {
    const unsigned v = sample_bytes == 2 ? (raster[2 * i] << 8U) | raster[2 * i + 1] : raster[i];
    if (static_cast<int>(v) > img.maxval) {
      scan.fail("PGM pixel " + std::to_string(i) + " is " + std::to_string(v) + ", above maxval " +
                std::to_string(img.maxval));
    }
    img.pixels[i] = static_cast<std::uint16_t>(v);
  }
}

void readPlainRaster(const std::string& bytes, PgmScanner& scan, PgmImage& img) {
  // Each plain value takes at least one digit and one separator: a header promising more values
  // than the rest of the file can hold is rejected before the pixels are allocated.
  const std::size_t available = bytes.size() - scan.pos();
  if (available / 2 + 1 < pixelCount(img)) {
    scan.fail("truncated PGM pixel data: " + dimensions(img) +
              " values cannot fit in the remaining " + std::to_string(available) + " bytes");
  }
  img.pixels.resize(pixelCount(img));
  for (std::size_t i = 0; i < img.pixels.size(); ++i) {
    const long v = scan.number("pixel value");
    if (v < 0) {
      scan.fail("truncated PGM pixel data: expected " + std::to_string(img.pixels.size()) +
                " values, found " + std::to_string(i));
    }
    if (v > img.maxval) {
      scan.fail("PGM pixel " + std::to_string(i) + " is " + std::to_string(v) + ", above maxval " +
                std::to_string(img.maxval));
    }
    img.pixels[i] = static_cast<std::uint16_t>(v);
  }
}

}  // namespace

PgmImage readPgm(const std::filesystem::path& path) {
  const std::string bytes = readWholeFile(path);
  PgmScanner scan(bytes, path);
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    scan.fail("bad PGM magic: expected \"P5\" (binary) or \"P2\" (plain)");
  }
  const bool binary = bytes[1] == '5';
  scan.advance(2);
  PgmImage img;
  img.width = static_cast<int>(scan.headerNumber("width", 1, limits::kMaxGridSide));
  img.height = static_cast<int>(scan.headerNumber("height", 1, limits::kMaxGridSide));
  img.maxval = static_cast<int>(scan.headerNumber("maxval", 1, 65535));
  checkSize(scan, img);
  if (binary) {
    readBinaryRaster(bytes, scan, img);
  } else {
    readPlainRaster(bytes, scan, img);
  }
  return img;
}

std::string encodePgm(int width, int height, const std::vector<std::uint8_t>& pixels,
                      const std::string& comment) {
  std::ostringstream header;
  header << "P5\n# " << comment << "\n" << width << " " << height << "\n255\n";
  std::string out = header.str();
  out.append(pixels.begin(), pixels.end());
  return out;
}

}  // namespace mrpb
