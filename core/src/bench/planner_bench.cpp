#include "mrpb/planner_bench.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>

#include "../common/atomic_file.hpp"
#include "mrpb/error.hpp"
#include "mrpb/plugin_catalog.hpp"
#include "mrpb/results_db.hpp"
#include "mrpb/scenario.hpp"

namespace mrpb {

namespace {

namespace fs = std::filesystem;

// Bumped when what a recording holds or how it is made changes meaning.
constexpr const char* kRecordingFormat = "MRPBOBS1/record-1";

void addStats(PlannerInstance& planner, std::vector<double>& values, CallTimes& out) {
  if (planner.statNames().empty()) return;
  planner.readStats(values);
  if (out.stat_names.empty()) {
    out.stat_names = planner.statNames();
    out.stat_sums.assign(out.stat_names.size(), 0.0);
  }
  for (std::size_t k = 0; k < values.size() && k < out.stat_sums.size(); ++k)
    if (std::isfinite(values[k])) out.stat_sums[k] += values[k];
}

void setCounters(benchmark::State& state, const CallSummary& s) {
  state.counters["calls"] = static_cast<double>(s.calls);
  state.counters["mean_ms"] = s.mean_ms;
  state.counters["median_ms"] = s.median_ms;
  state.counters["p95_ms"] = s.p95_ms;
  state.counters["p99_ms"] = s.p99_ms;
  state.counters["max_ms"] = s.max_ms;
  state.counters["no_command"] = s.no_command;
  state.counters["errors"] = s.errors;
  for (const auto& [name, mean] : s.stats) state.counters[name] = mean;
}

void append(const CallTimes& run, CallTimes& all) {
  all.seconds.insert(all.seconds.end(), run.seconds.begin(), run.seconds.end());
  all.counted_passes += run.counted_passes;
  all.counted_calls += run.counted_calls;
  all.no_command += run.no_command;
  all.errors += run.errors;
  if (all.stat_names.empty()) {
    all.stat_names = run.stat_names;
    all.stat_sums.assign(run.stat_sums.size(), 0.0);
  }
  for (std::size_t k = 0; k < run.stat_sums.size() && k < all.stat_sums.size(); ++k)
    all.stat_sums[k] += run.stat_sums[k];
}

// One pass over the recording; `counted` also takes the statuses and statistics, read with
// the timer paused.
void replayOnce(benchmark::State& state, PlannerInstance& planner, const ObservationLog& log,
                bool counted, CallTimes& run) {
  std::vector<double> stats;
  mrpb_command cmd{};
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (const auto path = log.newGlobalPath(i); !path.empty()) {
      state.PauseTiming();
      planner.setGlobalPath(path);
      state.ResumeTiming();
    }
    double s = 0.0;
    const mrpb_status status = planner.plan(log.observation(i), cmd, s);
    benchmark::DoNotOptimize(cmd);
    run.seconds.push_back(s);
    if (!counted) continue;
    state.PauseTiming();
    run.no_command += status == MRPB_STATUS_NO_COMMAND;
    run.errors += status == MRPB_STATUS_ERROR || status == MRPB_STATUS_INVALID_ARGUMENT;
    addStats(planner, stats, run);
    state.ResumeTiming();
  }
  if (!counted) return;
  ++run.counted_passes;
  run.counted_calls += log.size();
}

// A fresh planner after reset(seed); nullptr after SkipWithError.
std::unique_ptr<PlannerInstance> freshPlanner(benchmark::State& state, const PlannerFactory& make,
                                              const ObservationLog& log, std::uint64_t seed) {
  std::string error;
  try {
    auto planner = make(log.robot());
    if (planner->reset(seed) == MRPB_STATUS_OK) return planner;
    error = "reset failed: " + planner->lastError();
  } catch (const std::exception& e) {
    error = e.what();
  }
  state.SkipWithError(error.c_str());
  return nullptr;
}

std::string scenarioBytesHash(const BenchCase& c) {
  const Scenario s = loadScenario(c.scenario_file);
  std::string h = fileSha256(c.scenario_file);
  for (const fs::path& f : {s.sources.truth_map, s.sources.truth_world, s.sources.prior_map})
    if (!f.empty()) h.append(",").append(fileSha256(f));
  return h;
}

}  // namespace

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

CallSummary summarize(const CallTimes& t) {
  CallSummary s;
  if (t.seconds.empty() || t.counted_passes == 0) return s;
  const int passes = t.counted_passes;
  s.no_command = t.no_command / passes;
  s.errors = t.errors / passes;
  s.calls = t.counted_calls / static_cast<std::size_t>(passes);
  const double counted = static_cast<double>(std::max<std::size_t>(1, t.counted_calls));
  for (std::size_t k = 0; k < t.stat_names.size() && k < t.stat_sums.size(); ++k)
    s.stats[t.stat_names[k]] = t.stat_sums[k] / counted;
  const double n = static_cast<double>(t.seconds.size());
  s.mean_ms = 1e3 * std::accumulate(t.seconds.begin(), t.seconds.end(), 0.0) / n;
  s.median_ms = 1e3 * percentile(t.seconds, 0.50);
  s.p95_ms = 1e3 * percentile(t.seconds, 0.95);
  s.p99_ms = 1e3 * percentile(t.seconds, 0.99);
  s.max_ms = 1e3 * *std::max_element(t.seconds.begin(), t.seconds.end());
  return s;
}

void replayCalls(benchmark::State& state, const PlannerFactory& make, const ObservationLog& log,
                 std::uint64_t seed, CallTimes* all) {
  CallTimes run;
  if (log.size() == 0) state.SkipWithError("the recorded episode holds no plan() call");
  for (auto _ : state) {
    state.PauseTiming();
    std::unique_ptr<PlannerInstance> planner = freshPlanner(state, make, log, seed);
    if (!planner) break;
    state.ResumeTiming();
    replayOnce(state, *planner, log, run.counted_passes == 0, run);
  }
  if (run.seconds.empty()) return;
  setCounters(state, summarize(run));
  if (all != nullptr) append(run, *all);
}

void registerReplay(const std::string& name, PlannerFactory make,
                    std::shared_ptr<const ObservationLog> log, std::uint64_t seed, CallTimes* all) {
  benchmark::RegisterBenchmark(name.c_str(), [make = std::move(make), log, seed,
                                              all](benchmark::State& s) {
    replayCalls(s, make, *log, seed, all);
  })->Unit(benchmark::kMillisecond);
}

ObservationLog recordObservations(const EpisodeDef& def, PlannerInstance& planner,
                                  EpisodeResult* result) {
  ObservationLog log(toPluginRobot(def));
  EpisodeHooks hooks;
  hooks.on_call = [&](const CallView& call) { log.add(call); };
  EpisodeResult r = runEpisode(def, planner, hooks);
  if (result != nullptr) *result = std::move(r);
  return log;
}

std::string benchName(const BenchCase& c) {
  const std::string planner =
      c.default_params ? c.planner.id : c.planner.id + "@" + configId(c.full);
  return "PlannerCall/" + planner + "/" + c.scenario + "/" + c.test;
}

std::string recordingKey(const BenchCase& c) {
  const nlohmann::json key = {{"format", kRecordingFormat},
                              {"library_sha256", c.planner.library_sha256},
                              {"planner", c.planner.id},
                              {"params", c.full},
                              {"setup", c.setup.canonicalJson()},
                              {"scenario", scenarioBytesHash(c)},
                              {"test", c.test_index},
                              {"seed", c.seed}};
  return sha256Hex(key.dump());
}

CaseRecording loadOrRecord(const BenchCase& c, const fs::path& cache_dir) {
  CaseRecording r;
  r.key = recordingKey(c);
  const fs::path obs = cache_dir / (r.key + ".obs"), meta = cache_dir / (r.key + ".json");
  if (fs::exists(obs) && fs::exists(meta)) {
    try {
      std::ifstream in(meta);
      r.outcome = nlohmann::json::parse(in).at("outcome").get<std::string>();
      r.log = std::make_shared<const ObservationLog>(ObservationLog::load(obs));
      r.cached = true;
      return r;
    } catch (const std::exception& e) {  // a damaged entry is made again, not trusted
      std::fprintf(stderr, "note: %s: recording again: %s\n", obs.c_str(), e.what());
    }
  }
  EpisodeDef def = episodeFromScenario(loadScenario(c.scenario_file), c.test_index, c.setup);
  def.seed = c.seed;
  auto planner = createPlanner(c.planner, c.params, toPluginRobot(def));
  EpisodeResult result;
  ObservationLog log = recordObservations(def, *planner, &result);
  fs::create_directories(cache_dir);
  log.save(obs);
  r.outcome = std::string(outcomeName(result.outcome));
  writeFileAtomically(meta, nlohmann::json{{"planner", c.planner.id},
                                           {"params", c.full},
                                           {"scenario", c.scenario},
                                           {"test", c.test},
                                           {"seed", c.seed},
                                           {"outcome", r.outcome},
                                           {"calls", log.size()}}
                                .dump(2));
  r.log = std::make_shared<const ObservationLog>(std::move(log));
  return r;
}

}  // namespace mrpb
