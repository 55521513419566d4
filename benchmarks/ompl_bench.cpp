// Per-call cost of the OMPL plugin's plan() with default settings: on the synthetic wall
// observation of the OMPL unit tests (a fresh episode per call, so every call plans from
// scratch), and replaying a recorded episode (MRPB_OBS=obs.bin from `mrpb record`; the
// median_ms counter is the median call of the replay).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>

#include "../tests/unit/ompl/wall_scene.hpp"
#include "mrpb/observation_log.hpp"
#include "mrpb/ompl_local/control_planner.hpp"
#include "mrpb/ompl_local/geometric_planner.hpp"
#include "mrpb/ompl_local/teb_ompl_planner.hpp"

namespace {

using mrpb::ompl_local::ControlPlanner;
using mrpb::ompl_local::GeometricPlanner;
using mrpb::ompl_local::TebOmplPlanner;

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

// One iteration replays the whole log: reset, then each call in order with its new plans.
template <class Planner>
void replay(benchmark::State& state) {
  const char* file = std::getenv("MRPB_OBS");
  if (file == nullptr) {
    state.SkipWithError("set MRPB_OBS to an observation log (mrpb record)");
    return;
  }
  const mrpb::ObservationLog log = mrpb::ObservationLog::load(file);
  Planner planner(log.robot(), mrpb::Host(nullptr));
  std::vector<double> ms;
  for (auto _ : state) {
    planner.reset(1);
    for (std::size_t i = 0; i < log.size(); ++i) {
      const auto path = log.newGlobalPath(i);
      if (!path.empty()) {
        planner.setGlobalPath(
            {sizeof(mrpb_path_view), static_cast<std::uint32_t>(path.size()), path.data()});
      }
      mrpb_command cmd{sizeof(mrpb_command), {0.0, 0.0, 0.0}};
      const auto t0 = std::chrono::steady_clock::now();
      try {
        planner.plan(log.observation(i), cmd);
      } catch (const mrpb::NoCommand&) {
      }
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      benchmark::DoNotOptimize(cmd);
    }
  }
  std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
  state.counters["median_ms"] = ms.empty() ? 0.0 : ms[ms.size() / 2];
  state.counters["calls"] = static_cast<double>(log.size());
}

void planGeometric(benchmark::State& state, const char* name) {
  planFromScratch<GeometricPlanner>(state, name);
}
void planControl(benchmark::State& state, const char* name) {
  planFromScratch<ControlPlanner>(state, name);
}
void planTebOmpl(benchmark::State& state, const char* name) {
  planFromScratch<TebOmplPlanner>(state, name);
}

BENCHMARK_CAPTURE(planGeometric, RRTConnect, "RRTConnect")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(planGeometric, RRTstar, "RRTstar")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(planGeometric, BITstar, "BITstar")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(planGeometric, PRMstar, "PRMstar")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(planControl, SST, "SST")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(planControl, KPIECE1, "KPIECE1")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(planTebOmpl, RRTConnect, "RRTConnect")->Unit(benchmark::kMillisecond);
BENCHMARK(replay<GeometricPlanner>)->Name("replayGeometric")->Unit(benchmark::kMillisecond);
BENCHMARK(replay<ControlPlanner>)->Name("replayControl")->Unit(benchmark::kMillisecond);
BENCHMARK(replay<TebOmplPlanner>)->Name("replayTebOmpl")->Unit(benchmark::kMillisecond);

}  // namespace
