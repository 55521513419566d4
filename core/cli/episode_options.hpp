// The options that name one episode (planner, parameters, scenario and test or map and poses),
// shared by `mrpb run` and `mrpb record`.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mrpb/episode.hpp"
#include "mrpb/param_file.hpp"
#include "mrpb/planner_instance.hpp"
#include "mrpb/plugin_loader.hpp"
#include "mrpb/run_output.hpp"
#include "setup_options.hpp"

namespace mrpb::cli {

struct EpisodeOptions {
  std::string planner;
  std::string scenario;
  std::string test = "1";
  std::vector<std::string> plugin_files;
  std::string map, prior;
  std::vector<double> start, goal;
  std::vector<std::string> params;
  std::string params_file;
  std::uint64_t seed = 1;
  double time_limit = 0.0;
  SetupOptions setup;
};

void addEpisodeOptions(CLI::App& cmd, EpisodeOptions& o);

// Everything an episode needs, resolved and validated (throws mrpb::Error), without running any
// of the planner's code: its parameters are checked against what it declares.
struct PreparedEpisode {
  PlannerInfo planner;
  ParamList params;  // the preset's, the file's, then --param's
  EpisodeDef def;
  RunInfo info;
};

std::unique_ptr<PreparedEpisode> prepareEpisode(const EpisodeOptions& o);

// The episode's planner, loaded into this process (what its worker does).
std::unique_ptr<PlannerInstance> createPlanner(const PreparedEpisode& e);

}  // namespace mrpb::cli
