// Costmap updates from one 1081-beam scan (the paper's laser: -135..135 deg, 0.25 deg) of
// mrpb::Laser on office02's 5 cm ground truth: the local rolling costmap (MRPB: 5.5 m at 0.05 m
// over the 10 cm prior, obstacle_range 3, raytrace_range 4) and the global costmap over office02
// at 5 cm.
#include <benchmark/benchmark.h>

#include <optional>

#include "bench_data.hpp"
#include "mrpb/costmap.hpp"
#include "mrpb/laser.hpp"
#include "mrpb/map_io.hpp"

namespace {

std::optional<mrpb::OccupancyGrid> loadDataMap(const char* relative) {
  const auto dir = mrpb::bench::mrpbDataDir();
  if (!dir) return std::nullopt;
  return mrpb::loadMap(*dir / relative);
}

// office02's first start pose, and a second one 0.1 m on (one control period at 0.5 m/s),
// so that every update moves the window.
constexpr mrpb::Pose2 kPoseA{-12.547, 8.542, 0.0};
constexpr mrpb::Pose2 kPoseB{-12.447, 8.542, 0.05};

void runUpdates(benchmark::State& state, const mrpb::OccupancyGrid& truth,
                mrpb::LayeredCostmap& costmap) {
  const mrpb::Laser laser({}, truth);
  mrpb::LaserScan scan_a, scan_b;
  laser.scan(kPoseA, {}, scan_a);
  laser.scan(kPoseB, {}, scan_b);
  // Warm-up: the first two updates of a fixed costmap cover the whole map.
  for (int i = 0; i < 3; ++i) costmap.update(kPoseA, &scan_a);
  bool a = false;
  for (auto _ : state) {
    costmap.update(a ? kPoseA : kPoseB, a ? &scan_a : &scan_b);
    a = !a;
    benchmark::DoNotOptimize(costmap.grid().data.data());
  }
}

void BM_LocalCostmapUpdate(benchmark::State& state) {
  const auto truth = loadDataMap("maps/office02/map.yaml");
  const auto prior = loadDataMap("map10cm/office02/map.yaml");
  if (!truth || !prior) {
    state.SkipWithError("MRPB data not found (set MRPB_DATA)");
    return;
  }
  mrpb::LayeredCostmap costmap(mrpb::CostmapDef::local(), &*prior);
  runUpdates(state, *truth, costmap);
}
BENCHMARK(BM_LocalCostmapUpdate)->Unit(benchmark::kMicrosecond);

void BM_GlobalCostmapUpdate(benchmark::State& state) {
  const auto map = loadDataMap("maps/office02/map.yaml");
  if (!map) {
    state.SkipWithError("MRPB data not found (set MRPB_DATA)");
    return;
  }
  mrpb::LayeredCostmap costmap(mrpb::CostmapDef::global(), &*map);
  runUpdates(state, *map, costmap);
}
BENCHMARK(BM_GlobalCostmapUpdate)->Unit(benchmark::kMicrosecond);

}  // namespace
