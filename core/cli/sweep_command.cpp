// `mrpb sweep`: a grid, random or Latin-hypercube design over one planner's parameters, every
// configuration run on every chosen test by the suite engine (so it resumes and shards alike).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "checked_values.hpp"
#include "commands.hpp"
#include "mrpb/episode.hpp"
#include "mrpb/error.hpp"
#include "mrpb/plugin_catalog.hpp"
#include "mrpb/preset.hpp"
#include "mrpb/results_db.hpp"
#include "mrpb/scenario.hpp"
#include "mrpb/suite.hpp"
#include "mrpb/sweep_design.hpp"
#include "runner_options.hpp"

namespace mrpb::cli {

namespace {

constexpr int kMaxDraws = 100000;  // configurations of --random and --lhs

struct SweepOptions {
  std::string planner;
  SweepDesignDef design;
  std::vector<std::string> params;
  std::string params_file;
  RunnerOptions runner{.db = "mrpb-sweep.db", .name = "sweep"};
  bool dry_run = false;
};

PlannerInfo plannerInfo(const SweepOptions& o) {
  const std::vector<std::filesystem::path> named(o.runner.plugin_files.begin(),
                                                 o.runner.plugin_files.end());
  return PluginCatalog::discover(named, PluginRegistry::defaultSearchPath()).get(o.planner);
}

// A sweep as its options say: the planner, its design and the suite that runs the design.
struct Sweep {
  PlannerInfo type;
  SweepDesign design;
  SuiteDef def;
};

Sweep sweepOf(const SweepOptions& o) {
  Sweep s{plannerInfo(o), {}, {}};
  SweepDesignDef d = o.design;
  if (!o.params_file.empty()) d.fixed = loadParamFile(o.params_file);
  for (const auto& p : o.params) d.fixed.push_back(parseParamAssignment(p));
  s.design = makeSweepDesign(s.type, d);
  for (const auto& c : s.design.configs) s.def.planners.push_back({o.planner, c});
  applyRunnerOptions(o.runner, s.def);
  return s;
}

// One line per configuration: its stable id (of the full parameter set, the preset's included)
// and the swept values.
void printDesign(const PlannerInfo& type, const SweepDesign& design, const Preset& preset) {
  std::printf("%zu configurations of %s over", design.configs.size(), type.id.c_str());
  for (const auto& k : design.swept) std::printf(" %s", k.c_str());
  std::printf("\n");
  for (const ParamList& config : design.configs) {
    ParamList params = presetParams(preset, type.id);
    params.insert(params.end(), config.begin(), config.end());
    std::printf("  %s", configId(resolveParamValues(type, params)).c_str());
    for (std::size_t i = config.size() - design.swept.size(); i < config.size(); ++i)
      std::printf(" %s=%s", config[i].first.c_str(), config[i].second.c_str());
    std::printf("\n");
  }
}

void registerSweepOptions(CLI::App& cmd, SweepOptions& o) {
  cmd.add_option("--planner", o.planner, "Planner id (see `mrpb plugins`)")->required();
  cmd.add_option("--grid", o.design.grid,
                 "key=v1,v2,...: an axis of values (repeatable; axes multiply)");
  cmd.add_option("--range", o.design.ranges,
                 "key=lo:hi:step (an axis), or for --random/--lhs key=lo:hi or key (repeatable)");
  cmd.add_option("--random", o.design.random, "Draw N configurations uniformly")
      ->check(countIn(1, kMaxDraws));
  cmd.add_option("--lhs", o.design.lhs, "Draw N configurations as a Latin hypercube")
      ->check(countIn(1, kMaxDraws));
  cmd.add_option("--seed", o.design.seed, "Seed of the random and LHS draws")
      ->check(seedValue())
      ->capture_default_str();
  cmd.add_option("--param", o.params, "key=value set in every configuration (repeatable)");
  cmd.add_option("--params", o.params_file, "YAML file of parameters set in every configuration")
      ->check(CLI::ExistingFile);
  addRunnerOptions(cmd, o.runner);
}

}  // namespace

SuiteOfOptions addSweepOptions(CLI::App& cmd) {
  auto o = std::make_shared<SweepOptions>();
  registerSweepOptions(cmd, *o);
  return [o] { return suitesPerLatency(o->runner, sweepOf(*o).def); };
}

void addSweepCommand(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  auto* cmd = app.add_subcommand(
      "sweep", "Run a grid, random or Latin-hypercube design of one planner's parameters");
  registerSweepOptions(*cmd, *o);
  cmd->add_flag("--dry-run", o->dry_run, "Print the configurations and their ids; run nothing");
  cmd->callback([o] {
    const Sweep sweep = sweepOf(*o);
    const SuiteDef& def = sweep.def;
    printDesign(sweep.type, sweep.design, def.setup.preset);
    if (o->dry_run) return;
    for (const SuiteDef& d : suitesPerLatency(o->runner, def)) {
      const SuiteSummary s = runSuite(d);
      std::printf("sweep '%s', latency %s: %zu configurations, %s\n", d.name.c_str(),
                  latencyText(d.setup.latency).c_str(), sweep.design.configs.size(),
                  describe(s).c_str());
    }
    std::printf("results: %s\n", def.db.c_str());
  });
}

}  // namespace mrpb::cli
