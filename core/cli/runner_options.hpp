// The options that say which tests a suite runs and how (scenarios, seeds, plugins, database,
// workers, shard, limits, output), shared by `mrpb suite` and `mrpb sweep`.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "limit_options.hpp"
#include "mrpb/suite.hpp"
#include "setup_options.hpp"

namespace mrpb::cli {

// Every member has a default, so that a command can name only its own (designated initialisers).
struct RunnerOptions {
  std::string db;    // the default differs: mrpb-results.db for suites, mrpb-sweep.db for sweeps
  std::string name;  // stored with each episode
  std::string scenarios = "builtin";
  std::vector<std::string> plugin_files = {};
  std::vector<std::uint64_t> seeds = {1};
  std::string shard = "1/1";
  int jobs = 1;
  LimitOptions limits = {};
  bool keep_old_builds = false;
  SetupOptions setup = {};
  bool quiet = false;
};

void addRunnerOptions(CLI::App& cmd, RunnerOptions& o);

// Sets everything of `def` but its planners: name, scenarios, seeds, plugins, database, jobs,
// shard, worker limits, setup and progress. Throws mrpb::Error on a bad --scenarios, --shard or
// setup option.
void applyRunnerOptions(const RunnerOptions& o, SuiteDef& def);

// The suite once per --latency value, in the order given (one value: `def` itself).
std::vector<SuiteDef> suitesPerLatency(const RunnerOptions& o, const SuiteDef& def);

// "a,b,c" without empty items.
std::vector<std::string> splitList(const std::string& text);
// --shard K/N.
std::pair<int, int> parseShard(const std::string& text);

}  // namespace mrpb::cli
