// Suites: every (planner configuration, scenario, test, seed) episode, each in its own sandboxed
// worker process (mrpb/sandbox.hpp) so that a crash, hang or runaway allocation of a plugin
// fails that episode only, run in parallel, with every result committed to the results
// database as it arrives. No plugin code runs in the suite's own process. Rerunning the same
// suite skips the episodes already stored with the same build of the planner's library;
// --shard K/N runs a deterministic 1/N of them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "mrpb/episode_setup.hpp"
#include "mrpb/param_file.hpp"
#include "mrpb/sandbox.hpp"

namespace mrpb {

// One planner with one parameter set (the sweep engine makes many of these).
struct PlannerConfig {
  std::string planner_id;
  ParamList params;  // over the preset's; the database records the full set
};

struct SuiteDef {
  std::string name = "suite";
  std::vector<PlannerConfig> planners;
  std::vector<std::filesystem::path> scenarios;  // scenario files
  std::vector<std::uint64_t> seeds = {1};
  std::vector<std::filesystem::path> plugin_files;  // loaded besides the search path
  std::filesystem::path db = "mrpb-results.db";
  int jobs = 1;
  int shard_index = 1;  // K of --shard K/N, 1-based
  int shard_count = 1;  // N
  // Each episode's worker: wall clock (hang past it), CPU time (hang), address space (oom).
  SandboxDef limits;
  // On resume, keep episodes whose planner library changed since they ran (default: rerun).
  bool keep_old_builds = false;
  EpisodeSetup setup;    // preset (its planner parameters come first), supervision, noise, tracking
  bool progress = true;  // draw a progress bar on stderr when it is a terminal
  // Keep each episode's frames (for `mrpb view DB --episode KEY`) in the database's frames table.
  bool frames = false;
};

struct SuiteSummary {
  int total = 0;            // episodes of this shard
  int skipped = 0;          // already in the database
  int rerun_for_build = 0;  // stored, but their planner's library has changed since
  int ran = 0;
  int succeeded = 0;
  int failed = 0;  // any outcome but success
};

// Throws mrpb::Error before anything runs when a planner, parameter or scenario is invalid.
SuiteSummary runSuite(const SuiteDef& def);

// How many episodes each of `shards` shards of the suite holds (element K-1 for --shard K/N),
// as runSuite divides them; def's own shard is ignored. Runs no planner code.
std::vector<int> shardSizes(const SuiteDef& def, int shards);

// The outcome of an episode whose worker ended so: kSuccess for kReported (the report decides),
// planner_error, oom, hang or crash otherwise.
Outcome outcomeOfSandbox(SandboxEnd end);

// "12 episodes in this shard, 3 already done, 9 run: 8 succeeded, 1 failed", with the reruns of
// rebuilt planners when there are any.
std::string describe(const SuiteSummary& summary);

}  // namespace mrpb
