// PGM images (P5 and P2) through the map loader, which converts every pixel to occupancy.
#include <cstdint>

#include "fuzz_support.hpp"
#include "mrpb/map_io.hpp"

namespace {

const std::filesystem::path& mapYaml() {
  static const std::filesystem::path yaml = [] {
    const auto file = mrpb::fuzz::scratch() / "map.yaml";
    mrpb::fuzz::writeFile(file,
                          "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                          "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: scale\n");
    return file;
  }();
  return yaml;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& yaml = mapYaml();
  mrpb::fuzz::writeFile(yaml.parent_path() / "map.pgm", mrpb::fuzz::bytesOf(data, size));
  mrpb::fuzz::acceptCleanErrors([&] { mrpb::loadMap(yaml); });
  return 0;
}
