// The options that bound each episode's worker (wall clock, CPU time, memory) and say how much
// of the plugins' log reaches stderr; shared by every command that runs episodes.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "mrpb/sandbox.hpp"

namespace mrpb::cli {

struct LimitOptions {
  double wall_limit = 600.0;  // s per episode
  std::string cpu_limit;      // s per episode; "" = the wall limit, 0 = none
  std::string memory_limit;   // "" = defaultMemoryLimit(jobs), "none", or 512M, 8G, ...
  std::string log_level;      // "" = MRPB_PLUGIN_LOG or warning
};

void addLimitOptions(CLI::App& cmd, LimitOptions& o);

// The worker limits for `jobs` workers at once; sets the plugin log level. Throws mrpb::Error
// naming the option on a bad value.
SandboxDef applyLimitOptions(const LimitOptions& o, int jobs);

}  // namespace mrpb::cli
