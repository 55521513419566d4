#include "mrpb/episode_setup.hpp"

#include <charconv>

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

}  // namespace

EpisodeDef episodeFromScenario(const Scenario& s, std::size_t test) {
  if (test >= s.tests.size())
    throw Error(s.file.string() + ": scenario '" + s.name + "' has no test " +
                std::to_string(test + 1));
  const ScenarioTest& t = s.tests[test];
  EpisodeDef def;
  def.truth = s.truth;
  def.prior = s.prior;
  def.pedestrians = s.pedestrians;
  def.start = t.start;
  def.goal = t.goal;
  applyRobot(s.robot, def.robot);
  applyLaser(s.laser, def.laser);
  def.local_costmap.robot_radius = def.robot.radius;
  def.global_costmap.robot_radius = def.robot.radius;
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
