#include "mrpb/dwa/stop_rotate_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mrpb::dwa {
namespace {

// base_local_planner's sign(): zero counts as positive.
double sign(double v) { return v < 0.0 ? -1.0 : 1.0; }

bool stopped(const GoalSettings& s, const mrpb_twist2& v) {
  return std::fabs(v.omega) <= s.theta_stopped_vel && std::fabs(v.vx) <= s.trans_stopped_vel &&
         std::fabs(v.vy) <= s.trans_stopped_vel;
}

}  // namespace

double shortestAngularDistance(double from, double to) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  // angles::normalize_angle: fmod into [0, 2pi), then shift above pi down.
  double a = std::fmod(std::fmod(to - from, kTwoPi) + kTwoPi, kTwoPi);
  if (a > std::numbers::pi) a -= kTwoPi;
  return a;
}

bool StopRotateController::isPositionReached(const GoalSettings& s, const mrpb_pose2& pose,
                                             const mrpb_pose2& goal) {
  if ((s.latch_xy_goal_tolerance && latched_) ||
      std::hypot(goal.x - pose.x, goal.y - pose.y) <= s.xy_goal_tolerance) {
    latched_ = true;
    return true;
  }
  return false;
}

bool StopRotateController::isGoalReached(const GoalSettings& s, const mrpb_pose2& pose,
                                         const mrpb_twist2& vel, const mrpb_pose2& goal) {
  if (!isPositionReached(s, pose, goal)) return false;
  return std::fabs(shortestAngularDistance(pose.theta, goal.theta)) <= s.yaw_goal_tolerance &&
         stopped(s, vel);
}

bool StopRotateController::computeCommand(const GoalSettings& s, const mrpb_pose2& pose,
                                          const mrpb_twist2& vel, const mrpb_pose2& goal,
                                          double period, const CommandCheck& check,
                                          mrpb_twist2& cmd) {
  if (s.latch_xy_goal_tolerance) latched_ = true;
  cmd = {0.0, 0.0, 0.0};
  if (std::fabs(shortestAngularDistance(pose.theta, goal.theta)) <= s.yaw_goal_tolerance) {
    rotating_ = false;
    return true;
  }
  if (!rotating_ && !stopped(s, vel)) return stopWithAccLimits(s, vel, period, check, cmd);
  rotating_ = true;
  return rotateToGoal(s, pose, vel, goal, period, check, cmd);
}

bool StopRotateController::stopWithAccLimits(const GoalSettings& s, const mrpb_twist2& vel,
                                             double period, const CommandCheck& check,
                                             mrpb_twist2& cmd) const {
  // The y axis brakes with the x limit: base_local_planner's acc_lim_y equals acc_lim_x here.
  const mrpb_twist2 slower{
      sign(vel.vx) * std::max(0.0, std::fabs(vel.vx) - s.acc_lim_x * period),
      sign(vel.vy) * std::max(0.0, std::fabs(vel.vy) - s.acc_lim_x * period),
      sign(vel.omega) * std::max(0.0, std::fabs(vel.omega) - s.acc_lim_theta * period)};
  if (!check(slower)) return false;
  cmd = slower;
  return true;
}

bool StopRotateController::rotateToGoal(const GoalSettings& s, const mrpb_pose2& pose,
                                        const mrpb_twist2& vel, const mrpb_pose2& goal,
                                        double period, const CommandCheck& check,
                                        mrpb_twist2& cmd) const {
  const double diff = shortestAngularDistance(pose.theta, goal.theta);
  double w = std::min(s.max_vel_theta, std::max(s.min_vel_theta, std::fabs(diff)));
  const double reachable_max = std::fabs(vel.omega) + s.acc_lim_theta * period;
  const double reachable_min = std::fabs(vel.omega) - s.acc_lim_theta * period;
  w = std::min(std::max(w, reachable_min), reachable_max);
  // Slow enough to stop at the goal yaw with the angular acceleration limit.
  w = std::min(std::sqrt(2.0 * s.acc_lim_theta * std::fabs(diff)), w);
  const mrpb_twist2 turn{0.0, 0.0, diff > 0.0 ? w : -w};
  if (!check(turn)) return false;
  cmd = turn;
  return true;
}

}  // namespace mrpb::dwa
