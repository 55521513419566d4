#include "runner_options.hpp"

#include <sstream>

#include "checked_values.hpp"
#include "mrpb/error.hpp"
#include "mrpb/scenario.hpp"

namespace mrpb::cli {

namespace {

constexpr int kMaxJobs = 256;  // worker processes; far more than cores is only memory

}  // namespace

void addRunnerOptions(CLI::App& cmd, RunnerOptions& o) {
  cmd.add_option("--scenarios", o.scenarios, "Comma list of builtin | NAME | FILE | DIR")
      ->capture_default_str();
  cmd.add_option("--plugin", o.plugin_files, "Also load this plugin file")
      ->check(CLI::ExistingFile);
  cmd.add_option("--seeds", o.seeds, "Comma-separated episode seeds")
      ->delimiter(',')
      ->check(seedValue())
      ->capture_default_str();
  cmd.add_option("--db", o.db, "Results database (SQLite)")->capture_default_str();
  cmd.add_option("--name", o.name, "Suite name stored with each episode")->capture_default_str();
  cmd.add_option("--jobs,-j", o.jobs, "Episodes run in parallel")
      ->check(countIn(1, kMaxJobs))
      ->capture_default_str();
  cmd.add_option("--shard", o.shard, "Run only the K-th of N deterministic shards (K/N)")
      ->capture_default_str();
  addLimitOptions(cmd, o.limits);
  cmd.add_flag("--keep-old-builds", o.keep_old_builds,
               "On resume, keep episodes whose planner library changed since they ran");
  addSetupOptions(cmd, o.setup);
  cmd.add_flag("--quiet,-q", o.quiet, "No progress output");
}

void applyRunnerOptions(const RunnerOptions& o, SuiteDef& def) {
  def.name = o.name;
  const auto builtin = builtinScenarioDir();
  for (const auto& spec : splitList(o.scenarios))
    for (const auto& file : resolveScenarios(spec, builtin)) def.scenarios.push_back(file);
  if (def.scenarios.empty())
    throw Error("--scenarios '" + o.scenarios + "': no scenario files found");
  def.seeds = o.seeds;
  def.plugin_files.assign(o.plugin_files.begin(), o.plugin_files.end());
  if (o.db.empty()) throw Error("--db '': expected the results database's file name");
  def.db = o.db;
  def.jobs = o.jobs;
  std::tie(def.shard_index, def.shard_count) = parseShard(o.shard);
  def.limits = applyLimitOptions(o.limits, o.jobs);
  def.keep_old_builds = o.keep_old_builds;
  def.setup = resolveSuiteSetup(o.setup);
  def.progress = !o.quiet;
}

std::vector<SuiteDef> suitesPerLatency(const RunnerOptions& o, const SuiteDef& def) {
  std::vector<SuiteDef> out;
  for (const LatencyDef& l : parseLatencies(o.setup.latency)) {
    out.push_back(def);
    out.back().setup.latency = l;
  }
  return out;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::pair<int, int> parseShard(const std::string& text) {
  int k = 0, n = 0;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> k >> slash >> n) || slash != '/' || !in.eof())
    throw Error("--shard '" + text + "': expected K/N, e.g. 2/8");
  return {k, n};
}

}  // namespace mrpb::cli
