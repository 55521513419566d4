// A preset names an experimental setup: the host's robot, costmaps, safety distance and
// supervision, and the parameters of named planners. Built-in presets are YAML files in
// presets/ (installed to share/mrpb/presets); a user's own file works the same way. The
// values each built-in preset sets, and why, are in docs/presets.md.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mrpb/episode.hpp"
#include "mrpb/param_file.hpp"
#include "mrpb/scenario.hpp"

namespace mrpb {

struct Preset {
  std::string name = "none";  // "none": no preset
  std::string description;
  std::filesystem::path file;  // empty for "none"
  RobotOverrides robot;        // over RobotDef's defaults, under a scenario's own
  std::optional<double> local_costmap_resolution;  // m per cell
  std::optional<double> costmap_robot_radius;      // m, both costmaps' footprint (else the robot's)
  std::optional<double> inflation_radius;          // m, global costmap
  std::optional<double> cost_scaling_factor;       // 1/m, global costmap
  std::optional<double> safe_distance;             // m, d_safe of p_o
  std::optional<SupervisionDef> supervision;
  std::map<std::string, ParamList> planner_params;  // by planner id

  // Every setting as one canonical JSON text (sorted keys, exact numbers): what setup ids hash.
  std::string canonicalJson() const;
};

// The default of every command: the setup that reproduces the paper (docs/presets.md).
inline constexpr const char* kDefaultPreset = "paper";

// "none" (nothing changed), a built-in preset's name, or a preset file. Throws mrpb::Error
// naming the file, line and field, or listing the built-in presets for an unknown name.
Preset loadPreset(std::string_view name_or_file);

// The folder of the built-in presets: $MRPB_PRESETS if set, else the installed
// share/mrpb/presets if present, else the source tree's presets/.
std::filesystem::path builtinPresetDir();
std::vector<std::string> builtinPresetNames();

// The preset's parameters for one planner (empty when it names none).
ParamList presetParams(const Preset& preset, const std::string& planner_id);

}  // namespace mrpb
