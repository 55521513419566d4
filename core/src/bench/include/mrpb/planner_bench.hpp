// Timing plan() on a planner's own closed-loop calls, as Nav2's controller benchmarks do: the
// planner's episode on a test is recorded once (cached by planner build, parameters, setup and
// scenario), then its observations are replayed through a fresh instance as Google Benchmark
// iterations, one call each. `mrpb bench` and mrpb_bench's PlannerCall share this one path.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mrpb/episode_setup.hpp"
#include "mrpb/observation_log.hpp"
#include "mrpb/param_file.hpp"
#include "mrpb/planner_instance.hpp"

namespace benchmark {
class State;
}  // namespace benchmark

namespace mrpb {

// The q-quantile (0 <= q <= 1) of a non-empty sample, interpolated linearly between order
// statistics (as the episode metrics' C_p95).
double percentile(std::vector<double> sample, double q);

// The plan() calls of one benchmark. Times are kept for every call of every pass over the
// recording; statuses and the planner's statistics only for each run's first pass (the calls
// are the same on every pass, and reading statistics untimed costs timer pauses).
struct CallTimes {
  std::vector<double> seconds;
  int counted_passes = 0;  // passes whose statuses and statistics are below
  std::size_t counted_calls = 0;
  int no_command = 0, errors = 0;
  std::vector<std::string> stat_names;
  std::vector<double> stat_sums;  // per statistic, over the counted passes' calls
};

// Per call, except no_command and errors: per pass over the recording.
struct CallSummary {
  std::size_t calls = 0;  // per pass
  double mean_ms = 0, median_ms = 0, p95_ms = 0, p99_ms = 0, max_ms = 0;
  int no_command = 0, errors = 0;
  std::map<std::string, double> stats;  // mean per call
};

CallSummary summarize(const CallTimes& times);

// Makes a fresh instance with the benchmark's parameters set. Throws mrpb::Error.
using PlannerFactory = std::function<std::unique_ptr<PlannerInstance>(const mrpb_robot&)>;

// One benchmark run; an iteration is one pass over the recording: a fresh planner and
// reset(seed) (untimed), then for each recorded call the new global path (untimed, as c_i is)
// and plan(). Counters: calls (per pass), mean_ms, median_ms, p95_ms, p99_ms, max_ms (per
// call), no_command, errors (per pass) and each planner statistic's mean per call. The calls
// are added to `all` when it is given (it must outlive the run).
void replayCalls(benchmark::State& state, const PlannerFactory& make, const ObservationLog& log,
                 std::uint64_t seed, CallTimes* all = nullptr);

// Registers `name` as a replay of `log`, in milliseconds per pass. Nothing else is set on it,
// so that the name stays exactly `name` (Google Benchmark appends fixed iteration counts and
// the time kind to names).
void registerReplay(const std::string& name, PlannerFactory make,
                    std::shared_ptr<const ObservationLog> log, std::uint64_t seed,
                    CallTimes* all = nullptr);

// Runs the episode and keeps every observation the planner saw (what `mrpb record` writes).
ObservationLog recordObservations(const EpisodeDef& def, PlannerInstance& planner,
                                  EpisodeResult* result = nullptr);

// One planner configuration on one scenario test.
struct BenchCase {
  PlannerInfo planner;
  ParamList params;                         // set in order: the preset's, then the user's
  std::map<std::string, std::string> full;  // every parameter's value
  bool default_params = true;               // no parameters over the preset's
  std::filesystem::path scenario_file;
  std::string scenario, test;  // names
  std::size_t test_index = 0;
  std::uint64_t seed = 1;
  EpisodeSetup setup;
};

// "PlannerCall/dwa/office02/test1", with "@<config_id>" after the planner when parameters are
// set over the preset's: stable across runs and versions (no counts, no lengths).
std::string benchName(const BenchCase& c);

// The recording's cache key: SHA-256 over the planner library's hash, the planner, its full
// parameters, the setup, the scenario file's and its maps' bytes, the test, the seed and the
// observation format. mrpb's own version is not in it: a recording stays a real episode.
std::string recordingKey(const BenchCase& c);

struct CaseRecording {
  std::string key;  // recordingKey()
  std::shared_ptr<const ObservationLog> log;
  std::string outcome;  // how the recorded episode ended
  bool cached = false;  // read from the cache rather than recorded now
};

// The case's recording from `cache_dir` (<key>.obs and <key>.json), or its episode run and
// saved there first (atomically). Runs plugin code: call it in a sandbox. Throws mrpb::Error.
CaseRecording loadOrRecord(const BenchCase& c, const std::filesystem::path& cache_dir);

}  // namespace mrpb
