// Seeded procedural scenario generators (the built-in suite is made with them): mazes, office
// and mall floor plans, dense houses, narrow passages (U-turns, acute turns), crowds, and
// BARN's cellular-automaton worlds and pillar fields (with BARN's difficulty metrics per test).
// The same kind, definition and seed give the same map and scenario, bit for bit.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mrpb/planner.h"
#include "mrpb/scenario.hpp"

namespace mrpb {

struct GenerateDef {
  std::uint64_t seed = 1;
  std::string name;           // scenario name; empty: the kind
  double resolution = 0.05;   // m per cell of the generated map
  double width = 0.0;         // m; 0: the kind's default size
  double height = 0.0;        // m
  int tests = 3;              // start/goal pairs, each connected for the robot below
  int people = 0;             // people walking along the corridors (makes the scenario dynamic)
  std::vector<Rect> unknown;  // rectangles unknown in the prior (makes it partially unknown)
  // With unknown rectangles: each random test's route in the truth is at least this many times
  // its route with the rectangles free (the first, optimistic plan), so hidden walls matter.
  double min_detour = 1.0;
  double robot_radius =
      MRPB_PAPER_ROBOT_RADIUS;  // m; starts and goals keep this plus 0.1 m from obstacles
  // barn and pillars: a world is kept only if a disc of robot_radius + margin gets from the
  // start to the goal; barn's carved connection is that wide.
  double margin = 0.05;      // m
  double fill_ratio = 0.15;  // barn: share of the cells filled at random before smoothing
  int smoothing = 2;         // barn: iterations of the cellular automaton
  double density = 1.0;      // pillars: pillars tried per square metre of the field
};

struct GeneratedScenario {
  Scenario scenario;  // truth == prior == map (with `unknown` applied to the prior)
  OccupancyGrid map;
};

// maze, office, mall, house, uturn, acute, crowd, barn, pillars.
std::vector<std::string_view> generatorKinds();

// Throws mrpb::Error for an unknown kind or a definition the kind cannot satisfy.
GeneratedScenario generateScenario(std::string_view kind, const GenerateDef& def);

// Writes the map (mrpb::saveMap, map_yaml and its .pgm) and the scenario file referring to it,
// then loads the scenario back as a check.
void writeGeneratedScenario(GeneratedScenario& generated,
                            const std::filesystem::path& scenario_file,
                            const std::filesystem::path& map_yaml);

}  // namespace mrpb
