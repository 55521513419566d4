// One global plan across office02 at 5 cm (600 x 600 cells), MRPB office02 test 1: what the
// host pays at 1 Hz. The costs are the episode's global costmap (mrpb::LayeredCostmap with
// CostmapDef::global(): static, obstacle and inflation layers) over office02's 5 cm map.
#include <benchmark/benchmark.h>

#include <optional>
#include <vector>

#include "bench_data.hpp"
#include "mrpb/costmap.hpp"
#include "mrpb/global_planner.hpp"
#include "mrpb/map_io.hpp"

namespace {

const mrpb::Pose2 kStart{-12.547, 8.542, 0.0};

const std::optional<mrpb::CostGrid>& office02Costs() {
  static const std::optional<mrpb::CostGrid> costs = []() -> std::optional<mrpb::CostGrid> {
    const auto dir = mrpb::bench::mrpbDataDir();
    if (!dir) return std::nullopt;
    const mrpb::OccupancyGrid map = mrpb::loadMap(*dir / "maps/office02/map.yaml");
    mrpb::LayeredCostmap costmap(mrpb::CostmapDef::global(), &map);
    costmap.update(kStart, nullptr);
    return costmap.grid();
  }();
  return costs;
}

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
