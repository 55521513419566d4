// plan() of every planner the build's plugin folder offers, on observations recorded from MRPB
// episodes, replayed as Nav2's controller benchmarks do: a fresh instance, reset(seed), then for
// each recorded call set_global_path (where the episode had a new plan, untimed, as c_i is) and
// plan(). One iteration is one call and a repetition replays the whole recording once, so the
// reported time is the mean per call; p50/p95/max of the calls are counters (ms). Settings are
// the planners' defaults. Each planner replays its own episode on each MRPB scene, so its state
// (TEB's band, an OMPL path) evolves as in closed loop; replaying another planner's poses would
// leave TEB's band behind the robot and time bands ten times longer than any episode has.
// Files in MRPB_OBSERVATIONS are replayed by every planner (open loop).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "bench_registration.hpp"
#include "mrpb/error.hpp"
#include "mrpb/planner_instance.hpp"
#include "mrpb_scenes.hpp"
#include "observation_recordings.hpp"
#include "percentile.hpp"

namespace {

constexpr std::uint64_t kSeed = 1;

void replayCalls(benchmark::State& state, const std::shared_ptr<mrpb::PlannerType>& type,
                 const mrpb::ObservationLog& log) {
  mrpb::PlannerInstance planner(type, log.robot());
  if (planner.reset(kSeed) != MRPB_STATUS_OK) {
    state.SkipWithError(("reset failed: " + planner.lastError()).c_str());
    return;
  }
  std::vector<double> seconds;
  seconds.reserve(log.size());
  int no_command = 0, errors = 0;
  std::size_t i = 0;
  mrpb_command cmd{};
  for (auto _ : state) {
    if (const auto path = log.newGlobalPath(i); !path.empty()) {
      state.PauseTiming();
      planner.setGlobalPath(path);
      state.ResumeTiming();
    }
    double s = 0.0;
    const mrpb_status status = planner.plan(log.observation(i++), cmd, s);
    benchmark::DoNotOptimize(cmd);
    no_command += status == MRPB_STATUS_NO_COMMAND;
    errors += status == MRPB_STATUS_ERROR || status == MRPB_STATUS_INVALID_ARGUMENT;
    seconds.push_back(s);
  }
  state.counters["calls"] = static_cast<double>(seconds.size());
  state.counters["p50_ms"] = 1e3 * mrpb::bench::percentile(seconds, 0.50);
  state.counters["p95_ms"] = 1e3 * mrpb::bench::percentile(seconds, 0.95);
  state.counters["max_ms"] = 1e3 * *std::max_element(seconds.begin(), seconds.end());
  state.counters["no_command"] = no_command;
  state.counters["errors"] = errors;
}

std::string benchName(const std::string& planner, const mrpb::bench::Recording& r) {
  return "PlannerCall/" + planner + "/" + r.name;
}

void registerRecording(const std::shared_ptr<mrpb::PlannerType>& type,
                       const mrpb::bench::Recording& recording) {
  const std::string name = benchName(type->id(), recording);
  if (!mrpb::bench::selectedByFilter(name)) return;
  std::shared_ptr<const mrpb::ObservationLog> log;
  try {
    log = std::make_shared<const mrpb::ObservationLog>(mrpb::bench::loadRecording(recording));
    if (log->size() == 0) throw mrpb::Error(recording.file.string() + ": no observations");
  } catch (const std::exception& e) {
    mrpb::bench::registerSkipped(name, e.what());
    return;
  }
  benchmark::RegisterBenchmark(name.c_str(),
                               [type, log](benchmark::State& s) { replayCalls(s, type, *log); })
      ->Iterations(static_cast<benchmark::IterationCount>(log->size()))
      ->Unit(benchmark::kMillisecond);
}

void registerPlannerCalls() {
  if (mrpb::bench::buildPlugins().planners().empty()) {
    mrpb::bench::registerSkipped("PlannerCall", "no planner plugins in " MRPB_PLUGIN_BUILD_DIR);
    return;
  }
  for (const auto& type : mrpb::bench::buildPlugins().planners())
    for (const auto& recording : mrpb::bench::recordings(type->id()))
      registerRecording(type, recording);
}

[[maybe_unused]] const bool kRegistered = mrpb::bench::registerAtStartup(registerPlannerCalls);

}  // namespace
