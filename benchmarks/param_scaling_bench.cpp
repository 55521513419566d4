// How plan() time grows with each planner's cost-driving parameters: DWA's samples and
// simulation time, TEB's iteration counts and band length, OMPL's iteration budget. Every run
// replays the same recorded observations (a DWA episode on MRPB's office02, test 1; recorded
// once into the temp folder, or read from MRPB_PARAM_SCALING_OBS as `mrpb record` writes it),
// and reports the mean time of one plan() call (manual time: plan() alone, no replay overhead).
// Names are param_scaling/<planner>/<param>=<value>; `mrpb report --bench-json` plots them.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench_data.hpp"
#include "mrpb/episode_setup.hpp"
#include "mrpb/observation_log.hpp"
#include "mrpb/param_file.hpp"
#include "mrpb/planner_instance.hpp"
#include "mrpb/scenario.hpp"
#include "mrpb/scenario_import.hpp"

namespace {

constexpr std::size_t kWindow = 40;  // consecutive plan() calls replayed per iteration

struct Axis {
  std::string planner;
  mrpb::ParamList base;  // set before the swept parameter
  std::string key;
  std::vector<std::string> values;
};

const std::vector<Axis>& axes() {
  static const std::vector<Axis> a = {
      {"dwa", {}, "vx_samples", {"3", "6", "12", "24"}},
      {"dwa", {}, "vth_samples", {"10", "20", "40", "80"}},
      {"dwa", {}, "sim_time", {"0.85", "1.7", "3.4"}},
      {"teb_ipopt", {}, "no_inner_iterations", {"2", "5", "10"}},
      {"teb_ipopt", {}, "no_outer_iterations", {"1", "2", "4"}},
      {"teb_ipopt", {}, "max_global_plan_lookahead_dist", {"1", "2", "3", "4"}},
      {"ompl_geometric", {{"planner", "RRTstar"}}, "iterations", {"250", "500", "1000", "2000"}},
  };
  return a;
}

mrpb::PluginRegistry& registry() {
  static mrpb::PluginRegistry r = [] {
    mrpb::PluginRegistry reg;
    reg.loadDirectories({MRPB_PLUGIN_BUILD_DIR});
    return reg;
  }();
  return r;
}

mrpb::ObservationLog recordLog(const std::filesystem::path& data,
                               const std::filesystem::path& file) {
  const auto dir = std::filesystem::temp_directory_path() / "mrpb-param-scaling-scenarios";
  mrpb::Scenario scenario;
  for (const auto& f : mrpb::importMrpb(data, dir).scenario_files)
    if (f.stem() == "office02") scenario = mrpb::loadScenario(f);
  mrpb::EpisodeDef def = mrpb::episodeFromScenario(scenario, 0);
  mrpb::PlannerInstance dwa(registry().get("dwa"),
                            mrpb::toPluginRobot(def.robot, def.control_period));
  mrpb::ObservationLog log(mrpb::toPluginRobot(def.robot, def.control_period));
  mrpb::EpisodeHooks hooks;
  hooks.on_call = [&](const mrpb::CallView& call) { log.add(call); };
  mrpb::runEpisode(def, dwa, hooks);
  log.save(file);
  return log;
}

// The recorded observations, or nothing (with the reason) when the MRPB data is missing.
const mrpb::ObservationLog* observations(std::string& why) {
  static std::optional<mrpb::ObservationLog> log;
  static std::string error;
  if (!log && error.empty()) {
    try {
      const char* env = std::getenv("MRPB_PARAM_SCALING_OBS");
      const auto cached =
          std::filesystem::temp_directory_path() / "mrpb-param-scaling-office02.obs";
      if (env != nullptr && *env != '\0') {
        log = mrpb::ObservationLog::load(env);
      } else if (std::filesystem::exists(cached)) {
        log = mrpb::ObservationLog::load(cached);
      } else if (auto data = mrpb::bench::mrpbDataDir()) {
        log = recordLog(*data, cached);
      } else {
        error = "MRPB data not found (set MRPB_DATA or MRPB_PARAM_SCALING_OBS)";
      }
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  why = error;
  return log ? &*log : nullptr;
}

// The latest global path handed over at or before observation i.
std::span<const mrpb_pose2> pathBefore(const mrpb::ObservationLog& log, std::size_t i) {
  for (std::size_t j = i + 1; j-- > 0;)
    if (!log.newGlobalPath(j).empty()) return log.newGlobalPath(j);
  return {};
}

void replay(benchmark::State& state, const Axis& axis, const std::string& value) {
  std::string why;
  const mrpb::ObservationLog* log = observations(why);
  if (log == nullptr) return state.SkipWithError(why.c_str());
  std::unique_ptr<mrpb::PlannerInstance> planner;
  try {
    planner = std::make_unique<mrpb::PlannerInstance>(registry().get(axis.planner), log->robot());
    for (const auto& [k, v] : axis.base) planner->setParam(k, v);
    planner->setParam(axis.key, value);
  } catch (const std::exception& e) {
    return state.SkipWithError(e.what());
  }
  const std::size_t first = log->size() / 4, last = std::min(log->size(), first + kWindow);
  double calls = 0.0, failures = 0.0;
  for (auto _ : state) {
    planner->reset(1);
    planner->setGlobalPath(pathBefore(*log, first));
    double total = 0.0;
    for (std::size_t i = first; i < last; ++i) {
      if (i > first && !log->newGlobalPath(i).empty())
        planner->setGlobalPath(log->newGlobalPath(i));
      mrpb_command cmd{};
      double seconds = 0.0;
      if (planner->plan(log->observation(i), cmd, seconds) != MRPB_STATUS_OK) ++failures;
      total += seconds;
    }
    calls += static_cast<double>(last - first);
    state.SetIterationTime(total / static_cast<double>(last - first));
  }
  state.counters["not_ok_share"] = calls > 0.0 ? failures / calls : 0.0;
}

const bool registered = [] {
  for (const Axis& axis : axes())
    for (const std::string& value : axis.values)
      benchmark::RegisterBenchmark(
          ("param_scaling/" + axis.planner + "/" + axis.key + "=" + value).c_str(),
          [&axis, value](benchmark::State& s) { replay(s, axis, value); })
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
