// One 0.2 s control period of the simulator (20 steps of 10 ms: drive, pedestrians, Box2D,
// contacts) in office02 with the robot moving; no scan, no planner.
#include <benchmark/benchmark.h>

#include <vector>

#include "bench_data.hpp"
#include "mrpb/map_io.hpp"
#include "mrpb/world.hpp"

namespace {

// A clear spot of office02: no wall within 2.3 m (Chebyshev) of (0.725, 7.925).
constexpr mrpb::Vec2 kClear{0.725, 7.925};

// A walker looping around the robot's circle at 1.8 m from its centre, 0.3 m/s.
mrpb::Pedestrian walkerAround() {
  mrpb::Pedestrian p;
  p.name = "walker";
  const double x0 = kClear.x - 1.8, x1 = kClear.x + 1.8, y0 = kClear.y - 1.8, y1 = kClear.y + 1.8;
  p.waypoints = {{0, {x0, y0}}, {12, {x1, y0}}, {24, {x1, y1}}, {36, {x0, y1}}, {48, {x0, y0}}};
  return p;
}

void runControlPeriods(benchmark::State& state, std::vector<mrpb::Pedestrian> pedestrians) {
  const auto data = mrpb::bench::mrpbDataDir();
  if (!data) {
    state.SkipWithError("MRPB data not found (set MRPB_DATA)");
    return;
  }
  mrpb::WorldDef def;
  def.truth = mrpb::loadMap(*data / "maps/office02/map.yaml");
  def.pedestrians = std::move(pedestrians);
  def.start = {kClear.x, kClear.y - 1.0, 0.0};
  mrpb::World world(std::move(def));
  // A 1 m-radius circle around kClear: the robot keeps moving without touching anything.
  world.setCommand({0.5, 0.5});
  for (auto _ : state) {
    world.advance(0.2);
    benchmark::DoNotOptimize(world.robotPose());
  }
  state.counters["collisions"] = static_cast<double>(world.collisions().size());
  state.counters["rectangles"] = static_cast<double>(world.staticRectangleCount());
}

void BM_WorldControlPeriodOffice02(benchmark::State& state) { runControlPeriods(state, {}); }
BENCHMARK(BM_WorldControlPeriodOffice02)->Unit(benchmark::kMicrosecond);

void BM_WorldControlPeriodOffice02OnePedestrian(benchmark::State& state) {
  runControlPeriods(state, {walkerAround()});
}
BENCHMARK(BM_WorldControlPeriodOffice02OnePedestrian)->Unit(benchmark::kMicrosecond);

}  // namespace
