// The options that name planners and their parameters (--planners, --param, --params), shared
// by `mrpb suite` and `mrpb bench`.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "mrpb/suite.hpp"

namespace mrpb::cli {

struct PlannerOptions {
  std::string planners;
  std::vector<std::string> params;        // [PLANNER:]key=value
  std::vector<std::string> params_files;  // [PLANNER:]FILE
};

void addPlannerOptions(CLI::App& cmd, PlannerOptions& o);

// One configuration per planner id, files' parameters before --param ones. The PLANNER: prefix
// may be left out when one planner is named. Throws mrpb::Error naming the option.
std::vector<PlannerConfig> plannerConfigs(const PlannerOptions& o);

}  // namespace mrpb::cli
