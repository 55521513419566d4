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

void planOffice02(benchmark::State& state, const mrpb::GlobalPlannerDef& def) {
  const auto& costs = office02Costs();
  if (!costs) {
    state.SkipWithError("MRPB data not found: set MRPB_DATA");
    return;
  }
  const mrpb::Pose2 start{-12.547, 8.542, 0.0}, goal{13.059, 1.702, 0.0};
  mrpb::GlobalPlanner planner(def);
  std::vector<mrpb::Pose2> plan;
  for (auto _ : state) {
    if (!planner.makePlan(*costs, start, goal, plan)) {
      state.SkipWithError("no plan");
      return;
    }
    benchmark::DoNotOptimize(plan.data());
  }
  state.counters["poses"] = static_cast<double>(plan.size());
}

void BM_GlobalPlanOffice02(benchmark::State& state) { planOffice02(state, {}); }
BENCHMARK(BM_GlobalPlanOffice02)->Unit(benchmark::kMillisecond);

void BM_GlobalPlanOffice02AStar(benchmark::State& state) {
  mrpb::GlobalPlannerDef def;
  def.use_dijkstra = false;
  planOffice02(state, def);
}
BENCHMARK(BM_GlobalPlanOffice02AStar)->Unit(benchmark::kMillisecond);

}  // namespace
