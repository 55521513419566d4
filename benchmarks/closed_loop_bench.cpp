// Whole episodes: one closed-loop run of a planner on an MRPB test per iteration, with the
// paper's metrics as counters next to the timing, so that --benchmark_format=json files carry
// navigation results and compare with Google Benchmark's tools/compare.py. Counters: d_o (m),
// p_o (%), T (s), C (ms), f_ps (m^2), f_vs (m/s^2), S (m), success (0/1) and rtf, the real-time
// factor (simulated seconds per wall-clock second).
#include <benchmark/benchmark.h>

#include <exception>
#include <memory>
#include <string>

#include "bench_registration.hpp"
#include "mrpb/bench_runner.hpp"
#include "mrpb/episode.hpp"
#include "mrpb_scenes.hpp"

namespace {

void runEpisodes(benchmark::State& state, const std::shared_ptr<mrpb::PlannerType>& type,
                 const mrpb::EpisodeDef& def) {
  mrpb::PlannerInstance planner(type, mrpb::toPluginRobot(def));
  mrpb::EpisodeResult r;
  for (auto _ : state) r = mrpb::runEpisode(def, planner);
  const mrpb::Metrics& m = r.metrics;
  state.counters["d_o"] = m.d_o;
  state.counters["p_o"] = m.p_o;
  state.counters["T"] = m.T;
  state.counters["C"] = 1e3 * m.C;
  state.counters["f_ps"] = m.f_ps;
  state.counters["f_vs"] = m.f_vs;
  state.counters["S"] = m.S;
  state.counters["success"] = m.success ? 1.0 : 0.0;
  state.counters["rtf"] = r.log.empty() ? 0.0 : r.log.back().t / r.wall_time;
  state.SetLabel(std::string(mrpb::outcomeName(r.outcome)));
}

void registerClosedLoop() {
  for (const mrpb::bench::SceneRef& scene : mrpb::bench::defaultScenes()) {
    for (const char* id : {"dwa", "teb_nlopt"}) {
      const std::string name =
          "ClosedLoop/" + std::string(id) + "/" + mrpb::bench::sceneName(scene);
      if (!mrpb::selectedByFilter(name)) continue;
      try {
        auto def = std::make_shared<const mrpb::EpisodeDef>(mrpb::bench::mrpbEpisode(scene));
        auto type = mrpb::bench::buildPlugins().get(id);
        benchmark::RegisterBenchmark(
            name.c_str(), [type, def](benchmark::State& s) { runEpisodes(s, type, *def); })
            ->Iterations(1)
            ->Unit(benchmark::kMillisecond);
      } catch (const std::exception& e) {
        mrpb::bench::registerSkipped(name, e.what());
      }
    }
  }
}

[[maybe_unused]] const bool kRegistered = mrpb::bench::registerAtStartup(registerClosedLoop);

}  // namespace
