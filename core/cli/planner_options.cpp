#include "planner_options.hpp"

#include "mrpb/error.hpp"
#include "mrpb/param_file.hpp"
#include "runner_options.hpp"

namespace mrpb::cli {

namespace {

// "[planner:]rest": the planner prefix is optional when one planner is named.
std::pair<std::string, std::string> splitPlannerPrefix(const std::string& text,
                                                       const std::vector<PlannerConfig>& configs,
                                                       const char* option) {
  auto colon = text.find(':');
  auto eq = text.find('=');
  if (colon != std::string::npos && (eq == std::string::npos || colon < eq))
    return {text.substr(0, colon), text.substr(colon + 1)};
  if (configs.size() != 1)
    throw Error(std::string(option) + " '" + text + "': name the planner as PLANNER:" +
                (std::string(option) == "--param" ? "key=value" : "FILE") +
                " when several planners are named");
  return {configs.front().planner_id, text};
}

PlannerConfig& configOf(std::vector<PlannerConfig>& configs, const std::string& planner,
                        const std::string& text) {
  for (auto& c : configs)
    if (c.planner_id == planner) return c;
  throw Error("'" + text + "': planner '" + planner + "' is not in --planners");
}

}  // namespace

void addPlannerOptions(CLI::App& cmd, PlannerOptions& o) {
  cmd.add_option("--planners", o.planners, "Comma-separated planner ids")->required();
  cmd.add_option("--param", o.params, "[PLANNER:]key=value (repeatable)");
  cmd.add_option("--params", o.params_files, "[PLANNER:]FILE of parameters (repeatable)");
}

std::vector<PlannerConfig> plannerConfigs(const PlannerOptions& o) {
  std::vector<PlannerConfig> configs;
  for (const auto& id : splitList(o.planners)) configs.push_back({id, {}});
  if (configs.empty()) throw Error("--planners: expected a comma-separated list of planner ids");
  for (const auto& f : o.params_files) {
    auto [planner, file] = splitPlannerPrefix(f, configs, "--params");
    std::string named = planner;
    ParamList list = loadParamFile(file, &named);
    auto& c = configOf(configs, planner, f);
    c.params.insert(c.params.end(), list.begin(), list.end());
  }
  for (const auto& p : o.params) {
    auto [planner, kv] = splitPlannerPrefix(p, configs, "--param");
    configOf(configs, planner, p).params.push_back(parseParamAssignment(kv));
  }
  return configs;
}

}  // namespace mrpb::cli
