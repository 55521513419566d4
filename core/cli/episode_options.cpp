#include "episode_options.hpp"

#include <cstdio>

#include "checked_values.hpp"
#include "mrpb/episode_setup.hpp"
#include "mrpb/error.hpp"
#include "mrpb/input_limits.hpp"
#include "mrpb/map_io.hpp"
#include "mrpb/param_file.hpp"
#include "mrpb/plugin_catalog.hpp"
#include "mrpb/scenario.hpp"

namespace mrpb::cli {

namespace {

// A pose of the command line on the truth map: finite, inside the map, yaw in (-pi, pi].
Pose2 poseOn(const OccupancyGrid& map, const std::vector<double>& v, const std::string& option) {
  const Pose2 p = limits::checkedPose({v[0], v[1], v[2]}, option);
  if (!limits::insideGrid(map.info, p.x, p.y))
    throw Error(option + ": (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                ") is outside the map");
  return p;
}

void fromScenario(const EpisodeOptions& o, const EpisodeSetup& setup, PreparedEpisode& e) {
  const auto files = resolveScenarios(o.scenario, builtinScenarioDir());
  if (files.size() != 1)
    throw Error("--scenario '" + o.scenario + "': expected exactly one scenario");
  const Scenario s = loadScenario(files.front());
  const std::size_t test = findTest(s, o.test);
  e.def = episodeFromScenario(s, test, setup);
  e.info.scenario = s.name;
  e.info.test = s.tests[test].name;
  e.info.map = s.file.string();
}

void fromMap(const EpisodeOptions& o, const EpisodeSetup& setup, PreparedEpisode& e) {
  if (o.map.empty() || o.start.size() != 3 || o.goal.size() != 3)
    throw Error("give --scenario NAME [--test N], or --map M.yaml --start=x,y,yaw --goal=x,y,yaw");
  e.def.truth = loadMap(o.map);
  e.def.prior = o.prior.empty() ? e.def.truth : loadMap(o.prior);
  e.def.start = poseOn(e.def.truth, o.start, "--start");
  e.def.goal = poseOn(e.def.truth, o.goal, "--goal");
  applySetup(setup, e.def);
  e.info.map = o.map;
}

}  // namespace

void addEpisodeOptions(CLI::App& cmd, EpisodeOptions& o) {
  cmd.add_option("--planner", o.planner, "Planner id (see `mrpb plugins`)")->required();
  cmd.add_option("--scenario", o.scenario, "Scenario NAME or FILE (see `mrpb scenarios`)");
  cmd.add_option("--test", o.test, "Test of the scenario, by name or 1-based number")
      ->capture_default_str();
  cmd.add_option("--map", o.map, "Ground-truth map (ROS map.yaml), instead of a scenario")
      ->check(CLI::ExistingFile);
  cmd.add_option("--prior", o.prior, "Map the planner is given (default: the truth)")
      ->check(CLI::ExistingFile);
  cmd.add_option("--start", o.start, "Start pose x,y,yaw (m, m, rad)")->expected(3)->delimiter(',');
  cmd.add_option("--goal", o.goal, "Goal pose x,y,yaw (m, m, rad)")->expected(3)->delimiter(',');
  cmd.add_option("--plugin", o.plugin_files, "Also load this plugin file")
      ->check(CLI::ExistingFile);
  cmd.add_option("--param", o.params, "Planner parameter key=value (repeatable)");
  cmd.add_option("--params", o.params_file, "YAML file of planner parameters")
      ->check(CLI::ExistingFile);
  cmd.add_option("--seed", o.seed, "Episode seed")->check(seedValue())->capture_default_str();
  cmd.add_option("--time-limit", o.time_limit,
                 "Simulated time limit in s (default: from the shortest path)")
      ->check(positiveSeconds());
  addSetupOptions(cmd, o.setup);
}

std::unique_ptr<PreparedEpisode> prepareEpisode(const EpisodeOptions& o) {
  auto e = std::make_unique<PreparedEpisode>();
  const std::vector<std::filesystem::path> named(o.plugin_files.begin(), o.plugin_files.end());
  std::string note;
  e->planner =
      PluginCatalog::discover(named, PluginRegistry::defaultSearchPath()).get(o.planner, &note);
  if (!note.empty()) std::fprintf(stderr, "note: %s\n", note.c_str());
  const EpisodeSetup setup = resolveSetup(o.setup);
  o.scenario.empty() ? fromMap(o, setup, *e) : fromScenario(o, setup, *e);
  e->def.seed = o.seed;
  if (o.time_limit > 0.0) e->def.time_limit = o.time_limit;

  ParamList& params = e->params;
  params = presetParams(setup.preset, e->planner.id);
  if (!o.params_file.empty()) {
    const ParamList from_file = loadParamFile(o.params_file);
    params.insert(params.end(), from_file.begin(), from_file.end());
  }
  for (const auto& p : o.params) params.push_back(parseParamAssignment(p));

  e->info.planner_id = e->planner.id;
  e->info.planner_version = e->planner.version;
  e->info.library_sha256 = e->planner.library_sha256;
  e->info.params = resolveParamValues(e->planner, params);
  e->info.start = e->def.start;
  e->info.goal = e->def.goal;
  e->info.seed = e->def.seed;
  e->info.preset = setup.preset.name;
  e->info.setup_json = setup.canonicalJson();
  return e;
}

std::unique_ptr<PlannerInstance> createPlanner(const PreparedEpisode& e) {
  const std::string tag = e.info.planner_id + " " +
                          (e.info.scenario.empty() ? e.info.map : e.info.scenario) + "/" +
                          e.info.test + " seed " + std::to_string(e.info.seed);
  return mrpb::createPlanner(e.planner, e.params, toPluginRobot(e.def),
                             {tag, e.info.scenario, e.info.test});
}

}  // namespace mrpb::cli
