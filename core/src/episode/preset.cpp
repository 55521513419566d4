// Preset files (format: docs/presets.md).
#include "mrpb/preset.hpp"

#include <algorithm>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "../common/install_layout.hpp"
#include "../scenario/yaml_fields.hpp"
#include "mrpb/error.hpp"

namespace mrpb {

namespace {

using scenario::YamlFields;
namespace fs = std::filesystem;

void readCostmaps(const YamlFields& f, const YAML::Node& node, Preset& p) {
  f.requireMap(node, "costmaps");
  f.allowOnly(node, "costmaps",
              "local_resolution,robot_radius,inflation_radius,cost_scaling_factor");
  const auto positive = [&](const char* key, std::optional<double>& out) {
    if (node[key]) out = f.positive(node[key], std::string("costmaps.") + key);
  };
  positive("local_resolution", p.local_costmap_resolution);
  positive("robot_radius", p.costmap_robot_radius);
  positive("inflation_radius", p.inflation_radius);
  positive("cost_scaling_factor", p.cost_scaling_factor);
}

SupervisionDef readSupervision(const YamlFields& f, const YAML::Node& node) {
  f.requireMap(node, "supervision");
  f.allowOnly(node, "supervision",
              "controller_patience,planner_patience,recoveries,conservative_reset_distance,"
              "aggressive_reset_distance,rotate_min_velocity,no_progress_timeout");
  SupervisionDef s;
  s.enabled = true;
  const auto positive = [&](const char* key, double& out) {
    if (node[key]) out = f.positive(node[key], std::string("supervision.") + key);
  };
  positive("controller_patience", s.controller_patience);
  positive("planner_patience", s.planner_patience);
  positive("conservative_reset_distance", s.conservative_reset_distance);
  positive("rotate_min_velocity", s.rotate_min_velocity);
  positive("no_progress_timeout", s.no_progress_timeout);
  if (node["aggressive_reset_distance"])
    s.aggressive_reset_distance =
        f.number(node["aggressive_reset_distance"], "supervision.aggressive_reset_distance");
  if (const YAML::Node list = node["recoveries"]) {
    f.requireSequence(list, "supervision.recoveries");
    s.recoveries.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string field = "supervision.recoveries[" + std::to_string(i) + "]";
      try {
        s.recoveries.push_back(recoveryFromName(f.text(list[i], field)));
      } catch (const Error&) {
        f.fail(list[i], field, "conservative_reset, rotate or aggressive_reset");
      }
    }
  }
  return s;
}

void readPlanners(const YamlFields& f, const YAML::Node& node, Preset& p) {
  f.requireMap(node, "planners");
  for (const auto& kv : node) {
    const std::string id = f.text(kv.first, "planners (a planner id)");
    const std::string field = "planners." + id;
    f.requireMap(kv.second, field);
    ParamList& params = p.planner_params[id];
    for (const auto& param : kv.second) {
      const std::string key = f.text(param.first, field + " (a parameter name)");
      if (!param.second.IsScalar()) f.fail(param.second, field + "." + key, "a scalar value");
      params.emplace_back(key, param.second.Scalar());
    }
  }
}

Preset readPresetFile(const fs::path& file) {
  const YAML::Node root = YamlFields::load(file, "preset file");
  const YamlFields f(file);
  f.requireMap(root, "(top level)");
  f.allowOnly(root, "", "name,description,robot,costmaps,metrics,supervision,planners");
  Preset p;
  p.file = fs::absolute(file).lexically_normal();
  p.name = f.text(f.require(root, "name", ""), "name");
  if (p.name == "none") f.fail(root["name"], "name", "a name other than 'none' (no preset)");
  if (root["description"]) p.description = f.text(root["description"], "description");
  if (root["robot"]) p.robot = f.robot(root["robot"], "robot");
  if (root["costmaps"]) readCostmaps(f, root["costmaps"], p);
  if (const YAML::Node m = root["metrics"]) {
    f.requireMap(m, "metrics");
    f.allowOnly(m, "metrics", "safe_distance");
    if (m["safe_distance"])
      p.safe_distance = f.positive(m["safe_distance"], "metrics.safe_distance");
  }
  if (root["supervision"]) p.supervision = readSupervision(f, root["supervision"]);
  if (root["planners"]) readPlanners(f, root["planners"], p);
  return p;
}

nlohmann::json optionalJson(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

fs::path builtinPresetDir() {
  if (const char* env = std::getenv("MRPB_PRESETS"); env != nullptr && *env != '\0') return env;
  if (fs::path installed = installedDir(MRPB_INSTALL_PRESETS_DIR); !installed.empty())
    return installed;
  if (fs::is_directory(MRPB_INSTALL_PRESETS_DIR)) return MRPB_INSTALL_PRESETS_DIR;
  return MRPB_SOURCE_PRESETS_DIR;
}

std::vector<std::string> builtinPresetNames() {
  std::vector<std::string> names{"none"};
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(builtinPresetDir(), ec))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin() + 1, names.end());
  return names;
}

Preset loadPreset(std::string_view name_or_file) {
  const std::string spec(name_or_file);
  if (spec == "none") {
    Preset none;
    none.description = "no preset: mrpb's defaults";
    return none;
  }
  if (spec.find('/') != std::string::npos || spec.ends_with(".yaml")) {
    if (!fs::exists(spec)) throw Error("--preset " + spec + ": no such preset file");
    return readPresetFile(spec);
  }
  const fs::path file = builtinPresetDir() / (spec + ".yaml");
  if (!fs::exists(file)) {
    std::string known;
    for (const auto& n : builtinPresetNames()) known += (known.empty() ? "" : ", ") + n;
    throw Error("--preset " + spec + ": no such preset (built-in: " + known + "; or a .yaml file)");
  }
  return readPresetFile(file);
}

ParamList presetParams(const Preset& preset, const std::string& planner_id) {
  const auto it = preset.planner_params.find(planner_id);
  return it == preset.planner_params.end() ? ParamList{} : it->second;
}

std::string Preset::canonicalJson() const {
  nlohmann::json j;
  j["name"] = name;
  j["robot"] = {
      {"radius", optionalJson(robot.radius)}, {"max_vx", optionalJson(robot.max_vx)},
      {"min_vx", optionalJson(robot.min_vx)}, {"max_omega", optionalJson(robot.max_omega)},
      {"acc_vx", optionalJson(robot.acc_vx)}, {"acc_omega", optionalJson(robot.acc_omega)}};
  j["costmaps"] = {{"local_resolution", optionalJson(local_costmap_resolution)},
                   {"robot_radius", optionalJson(costmap_robot_radius)},
                   {"inflation_radius", optionalJson(inflation_radius)},
                   {"cost_scaling_factor", optionalJson(cost_scaling_factor)}};
  j["safe_distance"] = optionalJson(safe_distance);
  if (supervision) {
    nlohmann::json recoveries = nlohmann::json::array();
    for (const auto r : supervision->recoveries) recoveries.push_back(std::string(recoveryName(r)));
    j["supervision"] = {{"controller_patience", supervision->controller_patience},
                        {"planner_patience", supervision->planner_patience},
                        {"recoveries", recoveries},
                        {"conservative_reset_distance", supervision->conservative_reset_distance},
                        {"aggressive_reset_distance", supervision->aggressive_reset_distance},
                        {"rotate_min_velocity", supervision->rotate_min_velocity},
                        {"no_progress_timeout", supervision->no_progress_timeout}};
  } else {
    j["supervision"] = nullptr;
  }
  nlohmann::json planners = nlohmann::json::object();
  for (const auto& [id, params] : planner_params)
    for (const auto& [k, v] : params) planners[id][k] = v;
  j["planners"] = planners;
  return j.dump();  // nlohmann orders object keys; numbers print exactly
}

}  // namespace mrpb
