// Gazebo SDF worlds as scenarios use them: the shapes cut at the laser's height, their bounds
// as a grid, and the shapes rasterised into it.
#include <cstdint>

#include "fuzz_support.hpp"
#include "scenario/gazebo_world.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = mrpb::fuzz::scratch() / "world.world";
  mrpb::fuzz::writeFile(file, mrpb::fuzz::bytesOf(data, size));
  mrpb::fuzz::acceptCleanErrors([&] {
    const auto world = mrpb::scenario::readGazeboWorld(file, 0.2, 0.25);
    mrpb::OccupancyGrid grid(mrpb::scenario::boundsOf(world, 0.05, 1.0), mrpb::kOccupancyFree);
    mrpb::scenario::rasterize(world, grid);
  });
  return 0;
}
