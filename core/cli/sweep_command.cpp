// `mrpb sweep`: a grid, random or Latin-hypercube design over one planner's parameters, every
// configuration run on every chosen test by the suite engine (so it resumes and shards alike).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "mrpb/episode.hpp"
#include "mrpb/error.hpp"
#include "mrpb/planner_instance.hpp"
#include "mrpb/results_db.hpp"
#include "mrpb/scenario.hpp"
#include "mrpb/suite.hpp"
#include "mrpb/sweep_design.hpp"

namespace mrpb::cli {

namespace {

struct SweepOptions {
  std::string planner;
  std::string scenarios = "builtin";
  SweepDesignDef design;
  std::vector<std::string> params;
  std::string params_file;
  std::vector<std::string> plugin_files;
  std::vector<std::uint64_t> seeds = {1};
  std::string db = "mrpb-sweep.db";
  std::string name = "sweep";
  std::string shard = "1/1";
  int jobs = 1;
  double wall_limit = 600.0;
  bool track_pedestrians = false;
  bool dry_run = false;
  bool quiet = false;
};

std::shared_ptr<PlannerType> plannerType(const SweepOptions& o, PluginRegistry& registry) {
  for (const auto& f : o.plugin_files) registry.loadFile(f);
  registry.loadDirectories(PluginRegistry::defaultSearchPath());
  return registry.get(o.planner);
}

SuiteDef suiteDef(const SweepOptions& o, const SweepDesign& design) {
  SuiteDef def;
  def.name = o.name;
  for (const auto& c : design.configs) def.planners.push_back({o.planner, c});
  for (const auto& spec : splitList(o.scenarios))
    for (const auto& file : resolveScenarios(spec, builtinScenarioDir()))
      def.scenarios.push_back(file);
  if (def.scenarios.empty())
    throw Error("--scenarios '" + o.scenarios + "': no scenario files found");
  def.seeds = o.seeds;
  def.plugin_files.assign(o.plugin_files.begin(), o.plugin_files.end());
  def.db = o.db;
  def.jobs = o.jobs;
  std::tie(def.shard_index, def.shard_count) = parseShard(o.shard);
  def.episode_wall_limit = o.wall_limit;
  def.track_pedestrians = o.track_pedestrians;
  def.progress = !o.quiet;
  return def;
}

// One line per configuration: its stable id (of the full parameter set) and the swept values.
void printDesign(const std::shared_ptr<PlannerType>& type, const SweepDesign& design) {
  std::printf("%zu configurations of %s over", design.configs.size(), type->id().c_str());
  for (const auto& k : design.swept) std::printf(" %s", k.c_str());
  std::printf("\n");
  for (const ParamList& config : design.configs) {
    PlannerInstance probe(type, toPluginRobot(RobotDef{}, 0.2));
    for (const auto& [k, v] : config) probe.setParam(k, v);
    std::printf("  %s", configId(probe.paramValues()).c_str());
    for (std::size_t i = config.size() - design.swept.size(); i < config.size(); ++i)
      std::printf(" %s=%s", config[i].first.c_str(), config[i].second.c_str());
    std::printf("\n");
  }
}

}  // namespace

void addSweepCommand(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  auto* cmd = app.add_subcommand(
      "sweep", "Run a grid, random or Latin-hypercube design of one planner's parameters");
  cmd->add_option("--planner", o->planner, "Planner id (see `mrpb plugins`)")->required();
  cmd->add_option("--scenarios", o->scenarios, "Comma list of builtin | NAME | FILE | DIR")
      ->capture_default_str();
  cmd->add_option("--grid", o->design.grid,
                  "key=v1,v2,...: an axis of values (repeatable; axes multiply)");
  cmd->add_option("--range", o->design.ranges,
                  "key=lo:hi:step (an axis), or for --random/--lhs key=lo:hi or key (repeatable)");
  cmd->add_option("--random", o->design.random, "Draw N configurations uniformly")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--lhs", o->design.lhs, "Draw N configurations as a Latin hypercube")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", o->design.seed, "Seed of the random and LHS draws")
      ->capture_default_str();
  cmd->add_option("--param", o->params, "key=value set in every configuration (repeatable)");
  cmd->add_option("--params", o->params_file, "YAML file of parameters set in every configuration")
      ->check(CLI::ExistingFile);
  cmd->add_option("--plugin", o->plugin_files, "Also load this plugin file")
      ->check(CLI::ExistingFile);
  cmd->add_option("--seeds", o->seeds, "Comma-separated episode seeds")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--db", o->db, "Results database (SQLite)")->capture_default_str();
  cmd->add_option("--name", o->name, "Suite name stored with each episode")->capture_default_str();
  cmd->add_option("--jobs,-j", o->jobs, "Episodes run in parallel")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--shard", o->shard, "Run only the K-th of N deterministic shards (K/N)")
      ->capture_default_str();
  cmd->add_option("--wall-limit", o->wall_limit,
                  "Wall-clock seconds per episode before it counts as a hang")
      ->capture_default_str();
  cmd->add_flag("--track-pedestrians", o->track_pedestrians,
                "Give planners the pedestrians as moving obstacles");
  cmd->add_flag("--dry-run", o->dry_run, "Print the configurations and their ids; run nothing");
  cmd->add_flag("--quiet,-q", o->quiet, "No progress output");
  cmd->callback([o] {
    PluginRegistry registry;
    auto type = plannerType(*o, registry);
    SweepDesignDef d = o->design;
    if (!o->params_file.empty()) d.fixed = loadParamFile(o->params_file);
    for (const auto& p : o->params) d.fixed.push_back(parseParamAssignment(p));
    const SweepDesign design = makeSweepDesign(*type, d);
    printDesign(type, design);
    if (o->dry_run) return;
    const SuiteDef def = suiteDef(*o, design);
    const SuiteSummary s = runSuite(def);
    std::printf(
        "sweep '%s': %zu configurations, %d episodes in this shard, %d already done, %d run: %d "
        "succeeded, "
        "%d failed\n",
        def.name.c_str(), design.configs.size(), s.total, s.skipped, s.ran, s.succeeded, s.failed);
    std::printf("results: %s\n", def.db.c_str());
  });
}

}  // namespace mrpb::cli
