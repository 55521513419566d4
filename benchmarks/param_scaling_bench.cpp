// How plan() time grows with each planner's cost-driving parameters: DWA's samples and
// simulation time, TEB's iteration counts and band (lookahead length, pose spacing), OMPL's
// iteration budget. Every run replays the same recorded observations (DWA's episode on MRPB's
// office02, test 1, as observation_recordings.hpp records it, or MRPB_PARAM_SCALING_OBS, a file
// of `mrpb record`): a window of kWindow consecutive calls from a quarter into the episode.
// One iteration replays the window once from reset(); a run is a fixed kReplays iterations, so
// the slowest planners take seconds, not minutes. The time is the mean of one plan() call (manual
// time: plan() alone); p50_ms and p95_ms are the run's calls' percentiles.
// Names are param_scaling/<planner>/<param>=<value>; `mrpb report --bench-json` plots them.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "bench_registration.hpp"
#include "mrpb/bench_runner.hpp"
#include "mrpb/error.hpp"
#include "mrpb/param_file.hpp"
#include "mrpb/planner_bench.hpp"
#include "mrpb/planner_instance.hpp"
#include "mrpb_scenes.hpp"
#include "observation_recordings.hpp"

namespace {

constexpr std::size_t kWindow = 40;                // consecutive plan() calls per iteration
constexpr benchmark::IterationCount kReplays = 3;  // iterations per run (repetition)
constexpr const char* kPrefix = "param_scaling/";

struct Axis {
  std::string planner;
  mrpb::ParamList base;  // set before the swept parameter
  std::string key;
  std::vector<std::string> values;
};

std::vector<Axis> axes() {
  std::vector<Axis> a = {
      {"dwa", {}, "vx_samples", {"3", "6", "12", "24"}},
      {"dwa", {}, "vth_samples", {"10", "20", "40", "80"}},
      {"dwa", {}, "sim_time", {"0.85", "1.7", "3.4"}},
  };
  for (const char* teb : {"teb_nlopt", "teb_ipopt"}) {
    a.push_back({teb, {}, "no_inner_iterations", {"2", "5", "10"}});
    a.push_back({teb, {}, "no_outer_iterations", {"1", "2", "4"}});
    a.push_back({teb, {}, "max_global_plan_lookahead_dist", {"1", "2", "3", "4"}});
    a.push_back({teb, {}, "dt_ref", {"0.15", "0.3", "0.6"}});  // band poses ~ duration / dt_ref
  }
  a.push_back(
      {"ompl_geometric", {{"planner", "RRTstar"}}, "iterations", {"250", "500", "1000", "2000"}});
  return a;
}

std::string benchName(const Axis& axis, const std::string& value) {
  return kPrefix + axis.planner + "/" + axis.key + "=" + value;
}

mrpb::bench::Recording recording() {
  if (const char* env = std::getenv("MRPB_PARAM_SCALING_OBS"); env != nullptr && *env != '\0')
    return {"user", env, std::nullopt, {}};  // the user's file: nothing to record
  return mrpb::bench::sceneRecording({"office02", 0});
}

// The latest global path handed over at or before observation i.
std::span<const mrpb_pose2> pathBefore(const mrpb::ObservationLog& log, std::size_t i) {
  for (std::size_t j = i + 1; j-- > 0;)
    if (!log.newGlobalPath(j).empty()) return log.newGlobalPath(j);
  return {};
}

void replay(benchmark::State& state, mrpb::PlannerInstance& planner,
            const mrpb::ObservationLog& log) {
  const std::size_t first = log.size() / 4, last = std::min(log.size(), first + kWindow);
  std::vector<double> seconds;
  int not_ok = 0;
  for (auto _ : state) {
    planner.reset(1);
    planner.setGlobalPath(pathBefore(log, first));
    double total = 0.0;
    for (std::size_t i = first; i < last; ++i) {
      if (i > first && !log.newGlobalPath(i).empty()) planner.setGlobalPath(log.newGlobalPath(i));
      mrpb_command cmd{};
      double s = 0.0;
      not_ok += planner.plan(log.observation(i), cmd, s) != MRPB_STATUS_OK;
      benchmark::DoNotOptimize(cmd);
      seconds.push_back(s);
      total += s;
    }
    state.SetIterationTime(total / static_cast<double>(last - first));
  }
  state.counters["calls"] = static_cast<double>(seconds.size());
  state.counters["p50_ms"] = 1e3 * mrpb::percentile(seconds, 0.50);
  state.counters["p95_ms"] = 1e3 * mrpb::percentile(seconds, 0.95);
  state.counters["not_ok_share"] = not_ok / static_cast<double>(seconds.size());
}

void registerPoint(const Axis& axis, const std::string& value,
                   const std::shared_ptr<const mrpb::ObservationLog>& log) {
  auto run = [axis, value, log](benchmark::State& state) {
    std::unique_ptr<mrpb::PlannerInstance> planner;
    try {
      planner = std::make_unique<mrpb::PlannerInstance>(
          mrpb::bench::buildPlugins().get(axis.planner), log->robot());
      for (const auto& [k, v] : axis.base) planner->setParam(k, v);
      planner->setParam(axis.key, value);
    } catch (const std::exception& e) {
      return state.SkipWithError(e.what());
    }
    replay(state, *planner, *log);
  };
  benchmark::RegisterBenchmark(benchName(axis, value).c_str(), run)
      ->Iterations(kReplays)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
}

// Loads (or records) the observations only when the filter selects one of these benchmarks.
void registerParamScaling() {
  const std::vector<Axis> all = axes();
  const auto selected = [](const Axis& axis) {
    return std::any_of(axis.values.begin(), axis.values.end(), [&](const std::string& v) {
      return mrpb::selectedByFilter(benchName(axis, v));
    });
  };
  if (std::none_of(all.begin(), all.end(), selected)) return;
  std::shared_ptr<const mrpb::ObservationLog> log;
  try {
    log = std::make_shared<const mrpb::ObservationLog>(mrpb::bench::loadRecording(recording()));
    if (log->size() == 0) throw mrpb::Error("param_scaling: the recording has no observations");
  } catch (const std::exception& e) {
    mrpb::bench::registerSkipped("param_scaling", e.what());
    return;
  }
  for (const Axis& axis : all)
    for (const std::string& value : axis.values) registerPoint(axis, value, log);
}

[[maybe_unused]] const bool kRegistered = mrpb::bench::registerAtStartup(registerParamScaling);

}  // namespace
