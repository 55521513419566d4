// One TEB plan() per iteration with MRPB's settings (4 outer x 5 inner rounds) on a realistic
// observation: the 110 x 110 local costmap (0.05 m) of a curved corridor with a box, a 3.9 m
// curved global plan, and a robot already moving. The band is warm from earlier calls, as in an
// episode; each iteration restores that warm band so every call solves the same problem.
#include <benchmark/benchmark.h>

#include <memory>

#include "mrpb/teb/corridor_scene.hpp"
#include "mrpb/teb/ipopt_solver.hpp"
#include "mrpb/teb/nlopt_solver.hpp"
#include "mrpb/teb/teb_planner.hpp"

namespace {

using mrpb::teb::testing::CorridorScene;

template <class SolverT>
void runPlan(benchmark::State& state, bool pedestrian) {
  CorridorScene scene(pedestrian);
  scene.setRobot(CorridorScene::arcPose(0.1), {0.4, 0.0, 0.12});
  const mrpb_observation obs = scene.observation();
  const mrpb::teb::TebConfig cfg;  // MRPB defaults
  SolverT solver;
  mrpb::teb::TebPlanner warm(mrpb_robot_default());
  mrpb_command cmd{sizeof(mrpb_command), {}};
  for (int k = 0; k < 3; ++k) warm.plan(cfg, solver, obs, cmd);  // warm start as in an episode
  for (auto _ : state) {
    mrpb::teb::TebPlanner planner = warm;
    planner.plan(cfg, solver, obs, cmd);
    benchmark::DoNotOptimize(cmd);
  }
  const auto stats = warm.stats();
  state.counters["band_size"] = stats[3].value;
  state.counters["obstacles"] = stats[4].value;
  state.counters["obstacle_edges"] = stats[5].value;
  state.counters["iterations"] = stats[1].value;
}

void BM_TebNloptPlan(benchmark::State& state) { runPlan<mrpb::teb::NloptSolver>(state, false); }
void BM_TebIpoptPlan(benchmark::State& state) { runPlan<mrpb::teb::IpoptSolver>(state, false); }
void BM_TebNloptPlanPedestrian(benchmark::State& state) {
  runPlan<mrpb::teb::NloptSolver>(state, true);
}
void BM_TebIpoptPlanPedestrian(benchmark::State& state) {
  runPlan<mrpb::teb::IpoptSolver>(state, true);
}

}  // namespace

BENCHMARK(BM_TebNloptPlan)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TebIpoptPlan)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TebNloptPlanPedestrian)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TebIpoptPlanPedestrian)->Unit(benchmark::kMillisecond);
