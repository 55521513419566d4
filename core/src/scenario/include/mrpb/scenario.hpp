// A benchmark scenario: the ground-truth world, the prior map given to the planner, scripted
// pedestrians and a list of start/goal tests. Loaded from one YAML file (format in
// docs/scenarios.md); paths inside a file are relative to that file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mrpb/difficulty.hpp"
#include "mrpb/geometry.hpp"
#include "mrpb/grid.hpp"
#include "mrpb/pedestrian.hpp"

namespace mrpb {

// How the report groups scenarios (the paper's tables II, III and IV).
enum class ScenarioFamily { kStatic, kPartiallyUnknown, kDynamic };

std::string_view toString(ScenarioFamily family);  // "static", "partially_unknown", "dynamic"

struct ScenarioTest {
  std::string name;
  Pose2 start;  // m, m, rad
  Pose2 goal;
  std::optional<double> time_limit;  // s; overrides the scenario's and the suite's
  // BARN's difficulty metrics of the way from start to goal, as the generator measured them.
  std::optional<Difficulty> difficulty;
};

// Axis-aligned rectangle in the map frame (m), x0 <= x1 and y0 <= y1.
struct Rect {
  double x0 = 0.0;
  double y0 = 0.0;
  double x1 = 0.0;
  double y1 = 0.0;
};

// Per-scenario changes to the robot of the suite (planner.h's mrpb_robot); unset = unchanged.
struct RobotOverrides {
  std::optional<double> radius;     // m
  std::optional<double> max_vx;     // m/s
  std::optional<double> min_vx;     // m/s (negative: reverse allowed)
  std::optional<double> max_omega;  // rad/s
  std::optional<double> acc_vx;     // m/s^2
  std::optional<double> acc_omega;  // rad/s^2
};

// Per-scenario changes to the laser of the suite; unset = unchanged.
struct LaserOverrides {
  std::optional<int> beams;
  std::optional<double> fov;        // rad, centred on the heading
  std::optional<double> range_min;  // m
  std::optional<double> range_max;  // m
};

// Where the grids came from, as the file states them (absolute paths once loaded), so that a
// scenario can be written back (saveScenario) relative to another location.
struct ScenarioSources {
  std::filesystem::path truth_map;       // ROS map.yaml; empty if the truth is only a world
  std::filesystem::path truth_world;     // Gazebo SDF world; its static boxes/cylinders are added
  double world_resolution = 0.05;        // m per cell when the truth is rasterised from a world
  double laser_height = 0.2;             // m; world shapes are sliced at this height
  std::filesystem::path prior_map;       // empty: the prior is the truth
  std::vector<Rect> unknown_rectangles;  // set to unknown in the prior
};

struct Scenario {
  std::string name;
  ScenarioFamily family = ScenarioFamily::kStatic;
  std::string description;
  std::filesystem::path file;  // the scenario file it was loaded from
  // Ground truth: free or occupied only (a ROS map's unknown cells are free space without
  // geometry there, see docs/scenarios.md).
  OccupancyGrid truth;
  OccupancyGrid prior;  // what the planner is given; may hold unknown cells
  std::vector<Pedestrian> pedestrians;
  std::vector<ScenarioTest> tests;
  RobotOverrides robot;
  LaserOverrides laser;
  std::optional<double> time_limit;  // s, for every test without its own
  ScenarioSources sources;
};

// Reads and validates a scenario file, loads its maps and checks that every test's start and
// goal lie on free cells of the truth. Throws mrpb::Error naming the file, the line and the
// field (e.g. "tests[2].start") and what was expected.
Scenario loadScenario(const std::filesystem::path& file);

// Writes the scenario's description (not its grids: it refers to sources' map files, relative
// to the new file's folder when possible). loadScenario of the result gives the same scenario.
void saveScenario(const Scenario& scenario, const std::filesystem::path& file);

// The folder of the built-in suite: $MRPB_BUILTIN_SCENARIOS if set, else the installed
// share/mrpb/scenarios if present, else the source tree's scenarios/.
std::filesystem::path builtinScenarioDir();

// The scenario files a spec names: "builtin" (every *.yaml of builtin_dir), a scenario NAME
// (builtin_dir/NAME.yaml, else NAME.yaml in an imported folder given by MRPB_SCENARIOS), a
// FILE, or a DIR (its *.yaml scenario files, sorted). Comma lists are the caller's business.
std::vector<std::filesystem::path> resolveScenarios(std::string_view spec,
                                                    const std::filesystem::path& builtin_dir);

}  // namespace mrpb
