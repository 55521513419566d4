// `mrpb suite`: every (planner, scenario, test, seed) episode, in parallel worker processes,
// into the results database; reruns resume.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "mrpb/error.hpp"
#include "mrpb/results_db.hpp"
#include "mrpb/scenario.hpp"
#include "mrpb/suite.hpp"
#include "runner_options.hpp"

namespace mrpb::cli {

namespace {

struct SuiteOptions {
  std::string planners;
  std::vector<std::string> params;
  std::vector<std::string> params_files;
  RunnerOptions runner{.db = "mrpb-results.db", .name = "suite"};
};

// "[planner:]rest": the planner prefix is optional when the suite has one planner.
std::pair<std::string, std::string> splitPlannerPrefix(const std::string& text, const SuiteDef& def,
                                                       const char* option) {
  auto colon = text.find(':');
  auto eq = text.find('=');
  if (colon != std::string::npos && (eq == std::string::npos || colon < eq))
    return {text.substr(0, colon), text.substr(colon + 1)};
  if (def.planners.size() != 1)
    throw Error(std::string(option) + " '" + text + "': name the planner as PLANNER:" +
                (std::string(option) == "--param" ? "key=value" : "FILE") +
                " when the suite has several");
  return {def.planners.front().planner_id, text};
}

PlannerConfig& configOf(SuiteDef& def, const std::string& planner, const std::string& text) {
  for (auto& c : def.planners)
    if (c.planner_id == planner) return c;
  throw Error("'" + text + "': planner '" + planner + "' is not in --planners");
}

SuiteDef suiteDef(const SuiteOptions& o) {
  SuiteDef def;
  for (const auto& id : splitList(o.planners)) def.planners.push_back({id, {}});
  if (def.planners.empty())
    throw Error("--planners: expected a comma-separated list of planner ids");
  for (const auto& f : o.params_files) {
    auto [planner, file] = splitPlannerPrefix(f, def, "--params");
    std::string named = planner;
    ParamList list = loadParamFile(file, &named);
    auto& c = configOf(def, planner, f);
    c.params.insert(c.params.end(), list.begin(), list.end());
  }
  for (const auto& p : o.params) {
    auto [planner, kv] = splitPlannerPrefix(p, def, "--param");
    configOf(def, planner, p).params.push_back(parseParamAssignment(kv));
  }
  applyRunnerOptions(o.runner, def);
  return def;
}

}  // namespace

SuiteOfOptions addSuiteOptions(CLI::App& cmd) {
  auto o = std::make_shared<SuiteOptions>();
  cmd.add_option("--planners", o->planners, "Comma-separated planner ids")->required();
  cmd.add_option("--param", o->params, "[PLANNER:]key=value (repeatable)");
  cmd.add_option("--params", o->params_files, "[PLANNER:]FILE of parameters (repeatable)");
  addRunnerOptions(cmd, o->runner);
  return [o] { return suiteDef(*o); };
}

void addSuiteCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "suite", "Run every planner on every test of the scenarios, into a results database");
  const SuiteOfOptions suite = addSuiteOptions(*cmd);
  cmd->callback([suite] {
    const SuiteDef def = suite();
    const SuiteSummary s = runSuite(def);
    std::printf("suite '%s': %s\n", def.name.c_str(), describe(s).c_str());
    std::printf("results: %s\n", def.db.c_str());
  });
}

void addMergeCommand(CLI::App& app) {
  auto into = std::make_shared<std::string>();
  auto from = std::make_shared<std::vector<std::string>>();
  auto* cmd = app.add_subcommand("merge", "Join results databases (e.g. the shards of one suite)");
  cmd->add_option("--into", *into, "Database to merge into (created if missing)")->required();
  cmd->add_option("databases", *from, "Databases to merge from")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->callback([into, from] {
    if (into->empty()) throw Error("--into '': expected the results database's file name");
    ResultsDb db(*into);
    for (const auto& f : *from) {
      int n = db.mergeFrom(f);
      std::printf("%s: %d new episodes\n", f.c_str(), n);
    }
    std::printf("%s: %d episodes\n", into->c_str(), db.episodeCount());
  });
}

}  // namespace mrpb::cli
