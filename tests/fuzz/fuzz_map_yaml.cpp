// ROS map.yaml metadata; the image it may name, img.pgm, is a fixed 4 x 3 grey image.
#include <cstdint>

#include "fuzz_support.hpp"
#include "mrpb/map_io.hpp"

namespace {

const std::filesystem::path& mapYaml() {
  static const std::filesystem::path yaml = [] {
    const auto dir = mrpb::fuzz::scratch();
    mrpb::fuzz::writeFile(dir / "img.pgm", std::string("P5\n4 3\n255\n") +
                                               std::string("\xfe\xfe\x00\xcd\xfe\x00\x00\xfe"
                                                           "\xcd\xcd\xfe\x7f",
                                                           12));
    return dir / "map.yaml";
  }();
  return yaml;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& yaml = mapYaml();
  mrpb::fuzz::writeFile(yaml, mrpb::fuzz::bytesOf(data, size));
  mrpb::fuzz::acceptCleanErrors([&] { mrpb::loadMap(yaml); });
  return 0;
}
