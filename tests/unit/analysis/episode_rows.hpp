// Episode rows built in memory, for the analysis tests.
#pragma once

#include <string>

#include "mrpb/analysis.hpp"

namespace mrpb::testing {

// An episode of `planner` (config "000000000000", preset "") on (scenario, test, seed), with
// metrics T and d_o; its label is the planner id until assignLabels is run.
inline EpisodeRow episode(std::int64_t id, const std::string& planner, const std::string& test,
                          std::uint64_t seed, const std::string& outcome, double T, double d_o,
                          const std::string& family = "static") {
  EpisodeRow e;
  e.id = id;
  e.planner_id = e.label = planner;
  e.config_id = "000000000000";
  e.scenario = "office";
  e.test = test;
  e.family = family;
  e.seed = seed;
  e.outcome = outcome;
  e.metrics = {{"T", T}, {"d_o", d_o}};
  return e;
}

}  // namespace mrpb::testing
