#include "mrpb/episode_setup.hpp"

#include <charconv>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <utility>

#include "mrpb/error.hpp"

namespace mrpb {

namespace {

void applyRobot(const RobotOverrides& o, RobotDef& r) {
  if (o.radius) r.radius = *o.radius;
  if (o.max_vx) r.v_max = *o.max_vx;
  if (o.min_vx) r.v_min = *o.min_vx;
  if (o.max_omega) r.omega_max = *o.max_omega;
  if (o.acc_vx) r.acc_linear = *o.acc_vx;
  if (o.acc_omega) r.acc_angular = *o.acc_omega;
}

void applyLaser(const LaserOverrides& o, LaserDef& l) {
  if (o.beams) l.beam_count = *o.beams;
  if (o.fov) l.angle_min = -*o.fov / 2.0, l.angle_max = *o.fov / 2.0;
  if (o.range_min) l.range_min = *o.range_min;
  if (o.range_max) l.range_max = *o.range_max;
}

// Defaults, preset, then the scenario's robot: the footprint the stack plans with follows the
// robot unless the preset sets the costmaps' own.
void applyAll(const EpisodeSetup& setup, const RobotOverrides& scenario_robot, EpisodeDef& def) {
  const Preset& p = setup.preset;
  applyRobot(p.robot, def.robot);
  applyRobot(scenario_robot, def.robot);
  def.footprint_radius = p.costmap_robot_radius.value_or(def.robot.radius);
  def.local_costmap.robot_radius = def.global_costmap.robot_radius = def.footprint_radius;
  if (p.local_costmap_resolution) def.local_costmap.resolution = *p.local_costmap_resolution;
  if (p.inflation_radius) def.global_costmap.inflation_radius = *p.inflation_radius;
  if (p.cost_scaling_factor) def.global_costmap.cost_scaling_factor = *p.cost_scaling_factor;
  if (p.safe_distance) def.metrics.safe_distance = *p.safe_distance;
  if (p.supervision) def.supervision = *p.supervision;
  if (setup.supervision) def.supervision.enabled = *setup.supervision;
  def.noise = setup.noise;
  def.track_pedestrians = setup.track_pedestrians;
  def.latency = setup.latency;
}

}  // namespace

std::string EpisodeSetup::canonicalJson() const {
  nlohmann::json j = nlohmann::json::parse(preset.canonicalJson());
  j["supervision_override"] = supervision ? nlohmann::json(*supervision) : nlohmann::json(nullptr);
  j["noise"] = {{"laser_range", noise.laser_range},
                {"pose_xy", noise.pose_xy},
                {"pose_yaw", noise.pose_yaw},
                {"velocity", noise.velocity},
                {"omega", noise.omega}};
  j["track_pedestrians"] = track_pedestrians;
  if (latency.kind == LatencyDef::Kind::kFixed)
    j["latency"] = {{"kind", "fixed"}, {"seconds", latency.seconds}};
  if (latency.kind == LatencyDef::Kind::kMeasured)
    j["latency"] = {{"kind", "measured"}, {"deterministic", false}};
  if (latency.kind == LatencyDef::Kind::kScaled)
    j["latency"] = {{"kind", "scaled"},
                    {"factor", latency.factor},
                    {"median_ms", latency.median_ms},
                    {"seconds", latency.seconds}};
  return j.dump();
}

std::string EpisodeSetup::id() const {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : canonicalJson()) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return std::string(buf, 12);
}

void applySetup(const EpisodeSetup& setup, EpisodeDef& def) { applyAll(setup, {}, def); }

EpisodeDef episodeFromScenario(const Scenario& s, std::size_t test, const EpisodeSetup& setup,
                               std::shared_ptr<const EpisodeScene> scene) {
  if (test >= s.tests.size())
    throw Error(s.file.string() + ": scenario '" + s.name + "' has no test " +
                std::to_string(test + 1));
  const ScenarioTest& t = s.tests[test];
  EpisodeDef def;
  if (scene) {
    def.scene = std::move(scene);
  } else {
    def.truth = s.truth;
  }
  def.prior = s.prior;
  def.pedestrians = s.pedestrians;
  def.start = t.start;
  def.goal = t.goal;
  applyAll(setup, s.robot, def);
  applyLaser(s.laser, def.laser);
  if (t.time_limit)
    def.time_limit = *t.time_limit;
  else if (s.time_limit)
    def.time_limit = *s.time_limit;
  return def;
}

std::size_t findTest(const Scenario& s, const std::string& name) {
  for (std::size_t i = 0; i < s.tests.size(); ++i)
    if (s.tests[i].name == name) return i;
  std::size_t n = 0;
  auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), n);
  if (ec == std::errc() && end == name.data() + name.size() && n >= 1 && n <= s.tests.size())
    return n - 1;
  std::string known;
  for (const auto& t : s.tests) known += (known.empty() ? "" : ", ") + t.name;
  throw Error(s.file.string() + ": scenario '" + s.name + "' has no test '" + name +
              "' (tests: " + known + "; or a number 1.." + std::to_string(s.tests.size()) + ")");
}

}  // namespace mrpb
