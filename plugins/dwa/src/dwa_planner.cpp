#include "mrpb/dwa/dwa_planner.hpp"

#include <algorithm>
#include <cmath>

#include "mrpb/dwa/local_plan.hpp"
#include "mrpb/dwa/velocity_window.hpp"
#include "mrpb/error.hpp"

namespace mrpb::dwa {
namespace {

void requireUsable(const mrpb_costmap_view& m) {
  if (m.data == nullptr || m.width == 0 || m.height == 0 || !(m.resolution > 0.0))
    throw mrpb::Error(
        "dwa: observation.local_costmap: expected a non-empty costmap with a "
        "positive resolution");
}

GoalSettings goalSettings(const Params& p) {
  return {p.xy_goal_tolerance, p.yaw_goal_tolerance, p.latch_xy_goal_tolerance,
          p.trans_stopped_vel, p.theta_stopped_vel,  p.min_vel_theta,
          p.max_vel_theta,     p.acc_lim_x,          p.acc_lim_theta};
}

}  // namespace

DwaPlanner::DwaPlanner(const mrpb_robot& robot) : robot_(robot) {
  if (!(robot.radius > 0.0) || !(robot.control_period > 0.0))
    throw mrpb::Error("dwa: robot: expected radius > 0 and control_period > 0");
}

void DwaPlanner::reset() {
  global_plan_.clear();
  plan_set_ = false;
  oscillation_.resetFlags();
  stop_rotate_.reset();
  best_ = {};
}

void DwaPlanner::setPlan(std::span<const mrpb_pose2> plan) {
  stop_rotate_.resetLatching();
  oscillation_.resetFlags();
  global_plan_.assign(plan.begin(), plan.end());
  plan_set_ = true;
}

Params DwaPlanner::effective(const Params& p) const {
  Params e = p;
  e.max_vel_x = std::min(p.max_vel_x, robot_.max_vx);
  e.min_vel_x = std::max(p.min_vel_x, robot_.min_vx);
  e.max_vel_theta = std::min(p.max_vel_theta, robot_.max_omega);
  return e;
}

RolloutSettings DwaPlanner::rolloutSettings(const Params& p) const {
  return {p.sim_time,      p.sim_granularity, p.angular_sim_granularity,
          p.min_vel_trans, p.max_vel_trans,   p.min_vel_theta};
}

void DwaPlanner::configure(const Params& p) {
  // dwa_planner.cpp reconfigure: the distance biases are per metre, the grids count cells.
  const double res = map_.resolution();
  obstacle_.setScale(p.occdist_scale);
  obstacle_.configure({p.max_vel_trans, p.scaling_speed, p.max_scaling_factor, p.sum_scores});
  obstacle_.setFootprint(plugin::paddedCircleFootprint<Point2>(robot_.radius, p.footprint_padding));
  obstacle_.setCostmap(&map_);
  obstacle_.prepare();
  for (MapGridCritic* c : {&goal_front_, &alignment_, &path_, &goal_}) c->setCostmap(&map_);
  path_.setScale(res * p.path_distance_bias);
  goal_.setScale(res * p.goal_distance_bias);
  goal_front_.setScale(res * p.goal_distance_bias);
  goal_front_.setXShift(p.forward_point_distance);
  alignment_.setXShift(p.forward_point_distance);
  twirling_.setScale(p.twirling_scale);
  oscillation_.setResetThresholds(p.oscillation_reset_dist, p.oscillation_reset_angle);
}

void DwaPlanner::updatePlanAndLocalCosts(const mrpb_pose2& pose, const Params& p) {
  const mrpb_pose2& goal = local_plan_.back();
  const double sq_dist =
      (pose.x - goal.x) * (pose.x - goal.x) + (pose.y - goal.y) * (pose.y - goal.y);
  // The nose is drawn to where it will be before the final turn, not past the goal's yaw.
  front_plan_ = local_plan_;
  const double bearing = std::atan2(goal.y - pose.y, goal.x - pose.x);
  front_plan_.back().x += p.forward_point_distance * std::cos(bearing);
  front_plan_.back().y += p.forward_point_distance * std::sin(bearing);
  const double fpd_sq = p.forward_point_distance * p.forward_point_distance;
  alignment_.setScale(sq_dist > fpd_sq * p.cheat_factor ? map_.resolution() * p.path_distance_bias
                                                        : 0.0);
  path_grid_.setTargetCells(map_, local_plan_);
  goal_grid_.setLocalGoal(map_, local_plan_);
  goal_front_grid_.setLocalGoal(map_, front_plan_);
}

bool DwaPlanner::checkCommand(const mrpb_pose2& pose, const mrpb_twist2& cmd, const Params& p) {
  oscillation_.resetFlags();
  // A command slower than both minimum speeds yields no poses, and an empty trajectory passes.
  rollout(pose, cmd, rolloutSettings(p), check_traj_);
  return scoreTrajectory(critics_, check_traj_, -1.0) >= 0.0;
}

PlanOutcome DwaPlanner::stopAndRotate(const mrpb_observation& obs, const Params& p) {
  PlanOutcome out;
  out.mode = Mode::kStopRotate;
  auto check = [&](const mrpb_twist2& cmd) { return checkCommand(obs.pose, cmd, p); };
  out.ok = stop_rotate_.computeCommand(goalSettings(p), obs.pose, obs.velocity, global_plan_.back(),
                                       robot_.control_period, check, out.command);
  if (!out.ok) out.reason = "dwa: the stop-and-rotate command near the goal is in collision";
  return out;
}

PlanOutcome DwaPlanner::sampleWindow(const mrpb_observation& obs, const Params& p) {
  PlanOutcome out;
  const WindowLimits limits{p.min_vel_x, p.max_vel_x, p.max_vel_theta, p.acc_lim_x,
                            p.acc_lim_theta};
  const VelocityWindow w = dynamicWindow(obs.velocity, limits, robot_.control_period);
  dwa::sampleWindow(w, p.vx_samples, p.vth_samples, samples_);
  out.samples = static_cast<int>(samples_.size());
  findBestTrajectory(samples_, obs.pose, rolloutSettings(p), critics_, best_, out.selection,
                     geometry_ != nullptr && geometry_->enabled() ? geometry_ : nullptr);
  oscillation_.updateFlags(obs.pose, best_, p.min_vel_trans);
  out.best_cost = best_.cost;
  out.ok = best_.cost >= 0.0;
  if (out.ok) {
    out.command = best_.velocity;
  } else {
    out.reason = "dwa: every sampled trajectory was rejected by a critic";
  }
  return out;
}

PlanOutcome DwaPlanner::plan(const mrpb_observation& obs, const Params& params) {
  requireUsable(obs.local_costmap);
  if (!plan_set_ && obs.global_path.count > 0)
    global_plan_.assign(obs.global_path.poses, obs.global_path.poses + obs.global_path.count);
  PlanOutcome out;
  if (global_plan_.empty()) {
    out.reason = "dwa: no global plan";
    return out;
  }
  const Params p = effective(params);
  map_ = mrpb::plugin::CostmapView(obs.local_costmap);
  cutPlanToWindow(global_plan_, obs.pose, map_, local_plan_);
  if (local_plan_.empty()) {
    out.reason = "dwa: no pose of the global plan lies within the local costmap's reach";
    return out;
  }
  configure(p);
  updatePlanAndLocalCosts(obs.pose, p);
  const GoalSettings goal = goalSettings(p);
  // move_base asks isGoalReached before each command and then sends zero.
  if (stop_rotate_.isGoalReached(goal, obs.pose, obs.velocity, global_plan_.back())) {
    out.ok = true;
    out.mode = Mode::kGoalReached;
    return out;
  }
  if (stop_rotate_.isPositionReached(goal, obs.pose, global_plan_.back()))
    return stopAndRotate(obs, p);
  return sampleWindow(obs, p);
}

}  // namespace mrpb::dwa
