#include "limit_options.hpp"

#include <charconv>
#include <cmath>

#include "checked_values.hpp"
#include "mrpb/error.hpp"
#include "mrpb/planner_instance.hpp"

namespace mrpb::cli {

namespace {

double seconds(const std::string& text, const char* option) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v) || v < 0.0)
    throw Error(std::string(option) + " '" + text + "': expected seconds, a number >= 0");
  return v;
}

}  // namespace

void addLimitOptions(CLI::App& cmd, LimitOptions& o) {
  cmd.add_option("--wall-limit", o.wall_limit,
                 "Wall-clock seconds per episode before it counts as a hang")
      ->check(positiveSeconds())
      ->capture_default_str();
  cmd.add_option("--cpu-limit", o.cpu_limit,
                 "CPU seconds per episode, all threads (default: the wall limit; 0: none)");
  cmd.add_option("--memory-limit", o.memory_limit,
                 "Address space per episode's worker, e.g. 4G; past it the episode is 'oom' "
                 "(default: 80% of memory shared by the jobs, at most 16G; 'none')");
  cmd.add_option("--log-level", o.log_level,
                 "Lowest plugin log level shown and kept: debug, info, warning, error "
                 "(default: warning, or MRPB_PLUGIN_LOG)");
}

SandboxDef applyLimitOptions(const LimitOptions& o, int jobs) {
  SandboxDef def;
  if (!std::isfinite(o.wall_limit) || o.wall_limit <= 0.0)
    throw Error("--wall-limit " + std::to_string(o.wall_limit) + ": expected seconds > 0");
  def.wall_limit = o.wall_limit;
  def.cpu_limit = o.cpu_limit.empty() ? o.wall_limit : seconds(o.cpu_limit, "--cpu-limit");
  def.memory_limit = o.memory_limit.empty() ? defaultMemoryLimit(jobs)
                                            : parseMemorySize(o.memory_limit, "--memory-limit");
  if (!o.log_level.empty()) setPluginLogLevel(parseLogLevel(o.log_level));
  return def;
}

}  // namespace mrpb::cli
