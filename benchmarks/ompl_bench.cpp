// Per-call cost of the OMPL local planners' plan() with their default settings, on the
// synthetic wall observation of the OMPL unit tests (a fresh episode per call, so every call
// plans from scratch).
#include <benchmark/benchmark.h>

#include "../tests/unit/ompl/wall_scene.hpp"
#include "mrpb/ompl_local/control_planner.hpp"
#include "mrpb/ompl_local/geometric_planner.hpp"

namespace {

using mrpb::ompl_local::ControlPlanner;
using mrpb::ompl_local::GeometricPlanner;

template <class Planner>
void planFromScratch(benchmark::State& state, const char* planner_name) {
  const mrpb::ompl_test::WallScene scene;
  Planner planner(mrpb_robot_default(), mrpb::Host(nullptr));
  planner.params.planner = planner_name;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    planner.reset(seed++);
    mrpb_command cmd{sizeof(mrpb_command), {0.0, 0.0, 0.0}};
    try {
      planner.plan(scene.obs, cmd);
    } catch (const mrpb::NoCommand&) {
      state.counters["no_command"] += 1;
    }
    benchmark::DoNotOptimize(cmd);
  }
}

void planGeometric(benchmark::State& state, const char* name) {
  planFromScratch<GeometricPlanner>(state, name);
}
void planControl(benchmark::State& state, const char* name) {
  planFromScratch<ControlPlanner>(state, name);
}

BENCHMARK_CAPTURE(planGeometric, RRTConnect, "RRTConnect")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(planGeometric, RRTstar, "RRTstar")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(planGeometric, BITstar, "BITstar")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(planGeometric, PRMstar, "PRMstar")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(planControl, SST, "SST")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(planControl, KPIECE1, "KPIECE1")->Unit(benchmark::kMillisecond);

}  // namespace
