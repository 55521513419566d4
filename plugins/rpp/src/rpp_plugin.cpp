#include "mrpb/rpp/rpp_plugin.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mrpb/rpp/collision_check.hpp"
#include "mrpb/rpp/regulation.hpp"

namespace mrpb::rpp {

const mrpb::ParamSchema<Params>& Rpp::schema() {
  using S = mrpb::ParamSchema<Params>;
  static const S schema{
      S::real("max_linear_vel", &Params::max_linear_vel, 0.0, 10.0, "m/s",
              "Cruise speed before regulation (capped by the robot's limit)."),
      S::real("lookahead_dist", &Params::lookahead_dist, 0.01, 10.0, "m",
              "Carrot distance when the lookahead is not velocity scaled."),
      S::real("min_lookahead_dist", &Params::min_lookahead_dist, 0.01, 10.0, "m",
              "Smallest velocity-scaled lookahead."),
      S::real("max_lookahead_dist", &Params::max_lookahead_dist, 0.01, 10.0, "m",
              "Largest velocity-scaled lookahead."),
      S::real("lookahead_time", &Params::lookahead_time, 0.0, 100.0, "s",
              "Velocity-scaled lookahead: the distance covered in this time."),
      S::flag("use_velocity_scaled_lookahead_dist", &Params::use_velocity_scaled_lookahead_dist,
              "Scale the lookahead with the measured speed."),
      S::real("rotate_to_heading_angular_vel", &Params::rotate_to_heading_angular_vel, 0.0, 20.0,
              "rad/s", "Turn rate in place (capped by the robot's limit)."),
      S::flag("use_rotate_to_heading", &Params::use_rotate_to_heading,
              "Turn in place toward a carrot far off the heading, and to the goal's yaw."),
      S::real("rotate_to_heading_min_angle", &Params::rotate_to_heading_min_angle, 0.0, 3.1416,
              "rad", "Bearing of the carrot above which the robot turns in place."),
      S::real("goal_dist_tolerance", &Params::goal_dist_tolerance, 0.0, 10.0, "m",
              "Distance to the goal below which the robot only turns to the goal's yaw."),
      S::real("min_approach_linear_velocity", &Params::min_approach_linear_velocity, 0.0, 10.0,
              "m/s", "Slowest speed of the approach to the goal."),
      S::real("approach_velocity_scaling_dist", &Params::approach_velocity_scaling_dist, 0.0, 10.0,
              "m", "Remaining path length below which the robot slows toward the goal."),
      S::flag("use_regulated_linear_velocity_scaling",
              &Params::use_regulated_linear_velocity_scaling, "Slow down on tight arcs."),
      S::real("regulated_linear_scaling_min_radius", &Params::regulated_linear_scaling_min_radius,
              0.0, 100.0, "m", "Arc radius below which the speed is scaled down."),
      S::real("regulated_linear_scaling_min_speed", &Params::regulated_linear_scaling_min_speed,
              0.0, 10.0, "m/s", "Floor of the curvature and proximity regulations."),
      S::flag("use_cost_regulated_linear_velocity_scaling",
              &Params::use_cost_regulated_linear_velocity_scaling, "Slow down near obstacles."),
      S::real("cost_scaling_dist", &Params::cost_scaling_dist, 0.01, 10.0, "m",
              "Obstacle distance (from the robot's centre) below which the speed is scaled."),
      S::real("cost_scaling_gain", &Params::cost_scaling_gain, 0.0, 10.0, "",
              "Gain of the proximity regulation."),
      S::flag("use_collision_detection", &Params::use_collision_detection,
              "Refuse a command whose arc hits an obstacle within the horizon."),
      S::real("max_allowed_time_to_collision_up_to_carrot",
              &Params::max_allowed_time_to_collision_up_to_carrot, 0.0, 100.0, "s",
              "Horizon of the forward collision check.")};
  return schema;
}

Rpp::Rpp(const mrpb_robot& robot, const mrpb::Host&) : robot_(robot) {}

void Rpp::reset(std::uint64_t) {}

// The plan arrives with every observation, already pruned to the robot.
void Rpp::setGlobalPath(const mrpb_path_view&) {}

Rpp::Window Rpp::reachable(const mrpb_observation& obs) const {
  const double dv = robot_.acc_vx * robot_.control_period;
  const double dw = robot_.acc_omega * robot_.control_period;
  return {obs.velocity.vx - dv, obs.velocity.vx + dv,
          std::max(-robot_.max_omega, obs.velocity.omega - dw),
          std::min(robot_.max_omega, obs.velocity.omega + dw)};
}

mrpb_twist2 Rpp::turnInPlace(double angle, const mrpb_observation& obs) const {
  const double turn_speed = std::min(params.rotate_to_heading_angular_vel, robot_.max_omega);
  // The forward speed falls as fast as the robot brakes: Nav2 commands 0 and leaves the braking
  // to its velocity smoother, mrpb would count it as a limit violation.
  const Window w = reachable(obs);
  return {std::clamp(0.0, w.v_lo, w.v_hi), 0.0,
          rotateToHeading(angle, obs.velocity.omega, turn_speed, robot_.acc_omega,
                          robot_.control_period)};
}

mrpb_twist2 Rpp::track(const mrpb_observation& obs, const std::vector<Point>& path,
                       const Point& target) {
  const double kappa = curvature(target);
  stats_[StatSlot::kCurvature] = kappa;
  const double free = clearance(plugin::CostmapView(obs.local_costmap), obs.pose.x, obs.pose.y,
                                params.cost_scaling_dist);
  double v = regulatedSpeed(params, std::min(params.max_linear_vel, robot_.max_vx), kappa, free,
                            pathLength(path), std::hypot(path.back().x, path.back().y));
  // Within one period's acceleration, for the same reason as turnInPlace.
  const Window w = reachable(obs);
  const double omega = std::clamp(v * kappa, w.w_lo, w.w_hi);
  // Keep the arc when the turn rate is cut: slow down rather than leave the path.
  if (std::abs(omega) < std::abs(v * kappa)) v = std::abs(omega / kappa);
  return {std::clamp(v, w.v_lo, w.v_hi), 0.0, omega};
}

mrpb_twist2 Rpp::command(const mrpb_observation& obs, Mode& mode, double& carrot_distance) {
  const std::vector<Point> path = toRobotFrame(obs.global_path, obs.pose);
  const double lookahead = lookaheadDistance(params, obs.velocity.vx);
  const Point target = carrot(path, lookahead);
  if (geometry_.enabled()) keepCarrot(obs.pose, target);
  carrot_distance = std::hypot(target.x, target.y);
  stats_[StatSlot::kLookahead] = lookahead;
  const double to_goal = std::hypot(obs.goal.x - obs.pose.x, obs.goal.y - obs.pose.y);
  const double bearing = std::atan2(target.y, target.x);
  if (params.use_rotate_to_heading && to_goal < params.goal_dist_tolerance) {
    mode = Mode::kRotateToGoal;
    return turnInPlace(std::remainder(obs.goal.theta - obs.pose.theta, 2.0 * std::numbers::pi),
                       obs);
  }
  if (params.use_rotate_to_heading && std::abs(bearing) > params.rotate_to_heading_min_angle) {
    mode = Mode::kRotateToPath;
    return turnInPlace(bearing, obs);
  }
  mode = Mode::kTrack;
  return track(obs, path, target);
}

void Rpp::keepCarrot(const mrpb_pose2& pose, const Point& target) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  auto toMap = [&](double x, double y) {
    return mrpb_point2{pose.x + c * x - s * y, pose.y + s * x + c * y};
  };
  const mrpb_point2 m = toMap(target.x, target.y);
  geometry_.item("carrot", MRPB_GEOMETRY_POINTS, MRPB_STYLE_TARGET).add(m.x, m.y);
  // The circle through robot and carrot, tangent to the heading: what curvature() steers on.
  const double kappa = curvature(target), length = std::hypot(target.x, target.y);
  auto& arc = geometry_.item("arc", MRPB_GEOMETRY_POLYLINES, MRPB_STYLE_CHOSEN);
  constexpr int kPoints = 16;
  for (int i = 0; i < kPoints; ++i) {
    const double t = length * i / (kPoints - 1);
    const bool straight = std::abs(kappa) < 1e-9;
    const mrpb_point2 p = toMap(straight ? t : std::sin(kappa * t) / kappa,
                                straight ? 0.0 : (1.0 - std::cos(kappa * t)) / kappa);
    arc.add(p.x, p.y);
  }
}

mrpb_status Rpp::plan(const mrpb_observation& obs, mrpb_command& cmd) {
  if (obs.global_path.count == 0) throw mrpb::NoCommand("no global path yet");
  Mode mode = Mode::kTrack;
  double carrot_distance = 0.0;
  const mrpb_twist2 out = command(obs, mode, carrot_distance);
  stats_[StatSlot::kMode] = static_cast<double>(mode);
  const Projection proj{out.vx, out.omega, params.max_allowed_time_to_collision_up_to_carrot,
                        carrot_distance};
  if (params.use_collision_detection &&
      collisionImminent(obs.pose, proj, robot_.radius, plugin::CostmapView(obs.local_costmap)))
    throw mrpb::NoCommand("collision ahead on the commanded arc");
  cmd.velocity = out;
  return MRPB_STATUS_OK;
}

}  // namespace mrpb::rpp
