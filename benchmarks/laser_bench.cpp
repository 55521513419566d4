// One 1081-beam scan of the ground truth from poses inside the office02 scenario.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "bench_data.hpp"
#include "mrpb/laser.hpp"
#include "mrpb/map_io.hpp"

namespace {

// Known-free cells (inside the office walls) with no obstacle within `margin` cells.
std::vector<mrpb::Pose2> posesInside(const mrpb::OccupancyGrid& g, int count, int margin) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> ux(margin, g.info.width - 1 - margin);
  std::uniform_int_distribution<int> uy(margin, g.info.height - 1 - margin);
  std::uniform_real_distribution<double> heading(-3.14159, 3.14159);
  const auto clear = [&](int mx, int my) {
    for (int y = my - margin; y <= my + margin; ++y) {
      for (int x = mx - margin; x <= mx + margin; ++x) {
        if (g.at(x, y) != mrpb::kOccupancyFree) return false;
      }
    }
    return true;
  };
  std::vector<mrpb::Pose2> poses;
  while (static_cast<int>(poses.size()) < count) {
    const int mx = ux(rng);
    const int my = uy(rng);
    if (clear(mx, my))
      poses.push_back({g.info.mapToWorldX(mx), g.info.mapToWorldY(my), heading(rng)});
  }
  return poses;
}

void BM_LaserScanOffice02(benchmark::State& state) {
  const auto data = mrpb::bench::mrpbDataDir();
  if (!data) {
    state.SkipWithError("MRPB data not found (set MRPB_DATA)");
    return;
  }
  const mrpb::OccupancyGrid truth = mrpb::loadMap(*data / "maps/office02/map.yaml");
  const mrpb::Laser laser({}, truth);
  const std::vector<mrpb::Pose2> poses = posesInside(truth, 64, 4);
  mrpb::LaserScan scan;
  std::size_t i = 0;
  for (auto _ : state) {
    laser.scan(poses[i++ % poses.size()], {}, scan);
    benchmark::DoNotOptimize(scan.ranges.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(scan.ranges.size()));
}
BENCHMARK(BM_LaserScanOffice02)->Unit(benchmark::kMicrosecond);

}  // namespace
