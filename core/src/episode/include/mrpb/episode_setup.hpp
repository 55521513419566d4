// From what a user names (a scenario and test, or a map and two poses) to an EpisodeDef with
// MRPB's defaults for the robot, the laser and the planner stack.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>

#include <optional>
#include <string>

#include "mrpb/episode.hpp"
#include "mrpb/preset.hpp"
#include "mrpb/scenario.hpp"

namespace mrpb {

// What every episode of a command shares besides its planner and test: the preset, and the
// options that change an episode. Its id is part of every episode's key in a results database,
// so that one setup's results never stand in for another's.
struct EpisodeSetup {
  Preset preset;
  std::optional<bool> supervision;  // on or off over the preset's choice
  NoiseDef noise;
  bool track_pedestrians = false;
  LatencyDef latency;  // part of the id only when not kNone, so that older ids stay valid

  std::string canonicalJson() const;  // every setting, sorted keys, exact numbers
  std::string id() const;             // 12 hex digits, FNV-1a of canonicalJson()
};

// Test `test` of the scenario under the setup: mrpb's defaults, then the preset, then the
// scenario's own robot, laser and time-limit overrides. With a scene (which must be built from
// the scenario's truth), the truth is the scene's and is not copied. Throws mrpb::Error naming
// the scenario when the index is out of range.
EpisodeDef episodeFromScenario(const Scenario& scenario, std::size_t test,
                               const EpisodeSetup& setup = {},
                               std::shared_ptr<const EpisodeScene> scene = nullptr);

// The setup on a definition that has no scenario (a map and two poses): the same steps.
void applySetup(const EpisodeSetup& setup, EpisodeDef& def);

// The index of the test named `name`, or of "N" as a 1-based number; throws mrpb::Error
// listing the scenario's tests when there is no such test.
std::size_t findTest(const Scenario& scenario, const std::string& name);

}  // namespace mrpb
