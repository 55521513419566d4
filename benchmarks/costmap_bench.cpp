// Costmap updates from one 1081-beam scan (the paper's laser: -135..135 deg, 0.25 deg):
// the local rolling costmap (MRPB: 5.5 m at 0.05 m over the 10 cm prior, obstacle_range 3,
// raytrace_range 4) and the global costmap over office02 at 5 cm.
// Until the simulated laser is on main, the scan is closed-form: the walls of a 6 x 4 m room
// around the sensor, with a doorway of no-return beams.
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "bench_data.hpp"
#include "mrpb/costmap.hpp"
#include "mrpb/map_io.hpp"

namespace {

// Ranges from the sensor to an axis-aligned room of half-extents hx, hy centred on it.
mrpb::LaserScan roomScan(const mrpb::Pose2& sensor, double hx, double hy) {
  mrpb::LaserScan scan;
  scan.origin = sensor;
  scan.angle_min = -135.0 * std::numbers::pi / 180.0;
  scan.angle_increment = 0.25 * std::numbers::pi / 180.0;
  scan.ranges.resize(1081);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double a = sensor.theta + scan.angleOf(i);
    const double tx = std::abs(std::cos(a)) > 1e-12 ? hx / std::abs(std::cos(a)) : 1e9;
    const double ty = std::abs(std::sin(a)) > 1e-12 ? hy / std::abs(std::sin(a)) : 1e9;
    const bool doorway = scan.angleOf(i) > 0.7 && scan.angleOf(i) < 1.0;
    scan.ranges[i] =
        doorway ? std::numeric_limits<float>::infinity() : static_cast<float>(std::min(tx, ty));
  }
  return scan;
}

std::optional<mrpb::OccupancyGrid> loadDataMap(const char* relative) {
  const auto dir = mrpb::bench::mrpbDataDir();
  if (!dir) return std::nullopt;
  return mrpb::loadMap(*dir / relative);
}

// office02's first start pose, and a second one 0.1 m on (one control period at 0.5 m/s),
// so that every update moves the window.
constexpr mrpb::Pose2 kPoseA{-12.547, 8.542, 0.0};
constexpr mrpb::Pose2 kPoseB{-12.447, 8.542, 0.05};

void runUpdates(benchmark::State& state, mrpb::LayeredCostmap& costmap) {
  const mrpb::LaserScan scan_a = roomScan(kPoseA, 3.0, 2.0);
  const mrpb::LaserScan scan_b = roomScan(kPoseB, 2.9, 2.0);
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
  const auto prior = loadDataMap("map10cm/office02/map.yaml");
  if (!prior) {
    state.SkipWithError("MRPB data not found (set MRPB_DATA)");
    return;
  }
  mrpb::LayeredCostmap costmap(mrpb::CostmapDef::local(), &*prior);
  runUpdates(state, costmap);
}
BENCHMARK(BM_LocalCostmapUpdate)->Unit(benchmark::kMicrosecond);

void BM_GlobalCostmapUpdate(benchmark::State& state) {
  const auto map = loadDataMap("maps/office02/map.yaml");
  if (!map) {
    state.SkipWithError("MRPB data not found (set MRPB_DATA)");
    return;
  }
  mrpb::LayeredCostmap costmap(mrpb::CostmapDef::global(), &*map);
  runUpdates(state, costmap);
}
BENCHMARK(BM_GlobalCostmapUpdate)->Unit(benchmark::kMicrosecond);

}  // namespace
