// Scenario files. Beside the fuzzed file are a 20 x 20 map (map.yaml, free inside a wall) and a
// small world (world.world) that `truth:` and `prior:` may name. A scenario that loads must
// save and load again, and give an episode definition for its first test.
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "mrpb/episode_setup.hpp"
#include "mrpb/scenario.hpp"

namespace {

std::string walledImage() {
  std::string pixels;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) pixels += (x == 0 || y == 0 || x == 19 || y == 19) ? '\0' : '\xfe';
  return "P5\n20 20\n255\n" + pixels;
}

const std::filesystem::path& scenarioFile() {
  static const std::filesystem::path file = [] {
    const auto dir = mrpb::fuzz::scratch();
    mrpb::fuzz::writeFile(dir / "map.pgm", walledImage());
    mrpb::fuzz::writeFile(dir / "map.yaml",
                          "image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                          "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    mrpb::fuzz::writeFile(dir / "world.world",
                          "<sdf><world><model name='m'><pose>1 1 0 0 0 0</pose><link name='l'>"
                          "<collision name='c'><geometry><box><size>0.2 0.2 1</size></box>"
                          "</geometry></collision></link></model></world></sdf>");
    return dir / "scenario.yaml";
  }();
  return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& file = scenarioFile();
  mrpb::fuzz::writeFile(file, mrpb::fuzz::bytesOf(data, size));
  mrpb::fuzz::acceptCleanErrors([&] {
    const mrpb::Scenario s = mrpb::loadScenario(file);
    const auto saved = file.parent_path() / "saved.yaml";
    mrpb::saveScenario(s, saved);
    mrpb::loadScenario(saved);
    mrpb::episodeFromScenario(s, 0, mrpb::EpisodeSetup{});
  });
  return 0;
}
