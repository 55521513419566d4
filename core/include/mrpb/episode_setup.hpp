// From what a user names (a scenario and test, or a map and two poses) to an EpisodeDef with
// MRPB's defaults for the robot, the laser and the planner stack.
#pragma once

#include <cstddef>
#include <filesystem>

#include "mrpb/episode.hpp"
#include "mrpb/scenario.hpp"

namespace mrpb {

// Test `test` of the scenario, with its robot, laser and time-limit overrides applied.
// Throws mrpb::Error naming the scenario when the index is out of range.
EpisodeDef episodeFromScenario(const Scenario& scenario, std::size_t test);

// The index of the test named `name`, or of "N" as a 1-based number; throws mrpb::Error
// listing the scenario's tests when there is no such test.
std::size_t findTest(const Scenario& scenario, const std::string& name);

}  // namespace mrpb
