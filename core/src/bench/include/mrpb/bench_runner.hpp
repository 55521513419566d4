// `mrpb bench`: the per-call benchmarks of planner configurations on scenario tests. Each
// configuration runs in a sandbox of its own (mrpb/sandbox.hpp), one after the other so that
// they never share the CPU: it records what is not cached yet, then replays every case through
// Google Benchmark. A crash, hang or runaway allocation fails that configuration's benchmarks
// only. Results: Google Benchmark's console table, its JSON (what compare.py reads) and the
// database's bench_runs table.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "mrpb/planner_bench.hpp"
#include "mrpb/sandbox.hpp"

namespace mrpb {

struct BenchDef {
  std::vector<BenchCase> cases;  // one sandbox per run of cases with the same configuration
  std::filesystem::path cache_dir;
  SandboxDef limits;               // per configuration's sandbox
  std::filesystem::path db;        // bench_runs rows; empty: none
  std::filesystem::path json_out;  // Google Benchmark JSON of every case; empty: none
};

struct BenchSummary {
  int benchmarks = 0;                 // cases that produced a result
  int recorded = 0;                   // recordings made now (the others came from the cache)
  std::vector<std::string> failures;  // one line per configuration that failed
};

// Runs every case; the console table goes to `out`, the workers' notes and plugin log lines
// to stderr.
// Google Benchmark must have been initialised (benchmark::Initialize) with the flags to use.
// Throws mrpb::Error for a database or output file that cannot be written.
BenchSummary runBench(const BenchDef& def, std::FILE* out = stdout);

// Whether a benchmark of this name would run under --benchmark_filter (a regular expression
// searched in the name; a leading '-' negates it, as in Google Benchmark).
bool selectedByFilter(const std::string& name);

// The folder `mrpb bench` caches recordings in: $XDG_CACHE_HOME/mrpb/bench, else
// ~/.cache/mrpb/bench, else ./.mrpb-cache/bench.
std::filesystem::path defaultBenchCache();

}  // namespace mrpb
