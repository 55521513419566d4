// One global plan across office02 at 5 cm (600 x 600 cells), MRPB office02 test 1: what the
// host pays at 1 Hz. Costs: occupied lethal, unknown 255, inflated (inscribed 0.18 m, radius
// 0.5 m, scaling 10) by the exact brute force the planner tests use.
#include <benchmark/benchmark.h>

#include <optional>
#include <vector>

#include "../tests/unit/global_planner/planner_test_grids.hpp"
#include "bench_data.hpp"
#include "mrpb/global_planner.hpp"
#include "mrpb/map_io.hpp"

namespace {

const std::optional<mrpb::CostGrid>& office02Costs() {
  static const std::optional<mrpb::CostGrid> costs = []() -> std::optional<mrpb::CostGrid> {
    const auto dir = mrpb::bench::mrpbDataDir();
    if (!dir) return std::nullopt;
    const mrpb::OccupancyGrid map = mrpb::loadMap(*dir / "maps/office02/map.yaml");
    mrpb::CostGrid g(map.info, mrpb::kCostFree);
    for (std::size_t i = 0; i < map.data.size(); ++i) {
      if (map.data[i] == mrpb::kOccupancyUnknown) g.data[i] = mrpb::kCostUnknown;
      if (map.data[i] >= mrpb::kOccupancyOccupied) g.data[i] = mrpb::kCostLethal;
    }
    mrpb::testing::inflate(g);
    return g;
  }();
  return costs;
}

const mrpb::Pose2 kStart{-12.547, 8.542, 0.0};

void planOffice02(benchmark::State& state, const mrpb::GlobalPlannerDef& def,
                  const mrpb::Pose2& goal, bool reachable) {
  const auto& costs = office02Costs();
  if (!costs) {
    state.SkipWithError("MRPB data not found: set MRPB_DATA");
    return;
  }
  mrpb::GlobalPlanner planner(def);
  std::vector<mrpb::Pose2> plan;
  for (auto _ : state) {
    if (planner.makePlan(*costs, kStart, goal, plan) != reachable) {
      state.SkipWithError("unexpected planning outcome");
      return;
    }
    benchmark::DoNotOptimize(plan.data());
  }
  state.counters["poses"] = static_cast<double>(plan.size());
}

const mrpb::Pose2 kGoal{13.059, 1.702, 0.0};

void BM_GlobalPlanOffice02(benchmark::State& state) { planOffice02(state, {}, kGoal, true); }
BENCHMARK(BM_GlobalPlanOffice02)->Unit(benchmark::kMillisecond);

void BM_GlobalPlanOffice02AStar(benchmark::State& state) {
  mrpb::GlobalPlannerDef def;
  def.use_dijkstra = false;
  planOffice02(state, def, kGoal, true);
}
BENCHMARK(BM_GlobalPlanOffice02AStar)->Unit(benchmark::kMillisecond);

// The worst case at 1 Hz: a goal in a wall, so the wavefront floods every reachable cell
// (unknown ones included) before giving up.
void BM_GlobalPlanOffice02UnreachableGoal(benchmark::State& state) {
  planOffice02(state, {}, {-13.375, 0.025, 0.0}, false);
}
BENCHMARK(BM_GlobalPlanOffice02UnreachableGoal)->Unit(benchmark::kMillisecond);

}  // namespace
