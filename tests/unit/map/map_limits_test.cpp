// Hand-made map files whose headers promise more than they hold, or more than any map needs:
// each is a clean mrpb::Error naming the file, found before anything of the promised size is
// allocated (docs/input-limits.md).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>

#include "mrpb/error.hpp"
#include "mrpb/map_io.hpp"

namespace mrpb {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

class MapLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mrpb_map_limits_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // map.yaml naming map.pgm with `image_bytes`; returns the error and how long it took (s).
  std::pair<std::string, double> load(const std::string& image_bytes,
                                      const std::string& origin = "[0, 0, 0]",
                                      const std::string& resolution = "0.05") {
    std::ofstream(dir_ / "map.pgm", std::ios::binary) << image_bytes;
    std::ofstream(dir_ / "map.yaml")
        << "image: map.pgm\nresolution: " << resolution << "\norigin: " << origin
        << "\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n";
    const auto t0 = std::chrono::steady_clock::now();
    std::string error = "(no error)";
    try {
      loadMap(dir_ / "map.yaml");
    } catch (const Error& e) {
      error = e.what();
    }
    return {error, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
  }
  fs::path dir_;
};

// The 120-byte file: its header asks for 200000 x 200000 pixels (80 GB before).
TEST_F(MapLimits, AHugeHeaderIsRefusedWithoutAllocating) {
  const std::string header = "P5\n200000 200000\n65535\n";
  const auto [error, seconds] = load(header + std::string(120 - header.size(), '\0'));
  EXPECT_THAT(error, AllOf(HasSubstr("map.pgm"), HasSubstr("200000")));
  EXPECT_LT(seconds, 0.5);
}

// 20000 x 20000 fits the per-side limit but not the file: refused at once (795 MB and 3.6 s
// before), plain or binary.
TEST_F(MapLimits, AHeaderLargerThanTheFileIsRefusedAtOnce) {
  for (const char* magic : {"P5", "P2"}) {
    const auto [error, seconds] =
        load(std::string(magic) + "\n20000 20000\n255\n" + std::string(64, '1'));
    EXPECT_THAT(error, AllOf(HasSubstr("map.pgm"), HasSubstr("20000"))) << magic;
    EXPECT_LT(seconds, 0.5) << magic;
  }
  const auto [error, seconds] = load("P5\n4000 4000\n255\n" + std::string(100, '\0'));
  EXPECT_THAT(error, HasSubstr("truncated PGM pixel data: expected 16000000 bytes, found 100"));
  EXPECT_LT(seconds, 0.5);
}

TEST_F(MapLimits, MoreCellsThanTheLimitAreRefused) {
  const auto [error, seconds] = load("P5\n8192 8192\n255\n" + std::string(10, '\0'));
  EXPECT_THAT(error, AllOf(HasSubstr("map.pgm"), HasSubstr("beyond the limit")));
}

TEST_F(MapLimits, AnOriginOrResolutionBeyondTheCoordinateLimitIsRefused) {
  const std::string image = "P5\n2 2\n255\n" + std::string(4, '\xfe');
  EXPECT_THAT(load(image, "[1e300, 0, 0]").first, HasSubstr("origin x"));
  EXPECT_THAT(load(image, "[0, 0, 0]", "1e300").first, HasSubstr("far corner x"));
  EXPECT_EQ(load(image).first, "(no error)");
}

}  // namespace
}  // namespace mrpb
