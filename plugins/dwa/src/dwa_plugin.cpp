#include "mrpb/dwa/dwa_plugin.hpp"

namespace mrpb::dwa {

const mrpb::ParamSchema<Params>& Dwa::schema() {
  using S = mrpb::ParamSchema<Params>;
  static const S schema{
      S::real("max_vel_trans", &Params::max_vel_trans, 0.0, 10.0, "m/s",
              "Largest translational speed hypot(vx, vy) a sample may have."),
      S::real("min_vel_trans", &Params::min_vel_trans, 0.0, 10.0, "m/s",
              "Samples slower than this and than min_vel_theta are discarded."),
      S::real("max_vel_x", &Params::max_vel_x, 0.0, 10.0, "m/s",
              "Upper end of the forward speed window (clipped to the robot's limit)."),
      S::real("min_vel_x", &Params::min_vel_x, -10.0, 10.0, "m/s",
              "Lower end of the forward speed window; negative allows reversing."),
      S::real("max_vel_theta", &Params::max_vel_theta, 0.0, 20.0, "rad/s",
              "Largest rotational speed sampled, in both directions."),
      S::real("min_vel_theta", &Params::min_vel_theta, 0.0, 20.0, "rad/s",
              "Smallest rotational speed of an in-place turn."),
      S::real("acc_lim_x", &Params::acc_lim_x, 0.0, 100.0, "m/s^2",
              "Linear acceleration limit that bounds the dynamic window."),
      S::real("acc_lim_theta", &Params::acc_lim_theta, 0.0, 100.0, "rad/s^2",
              "Angular acceleration limit that bounds the dynamic window."),
      S::real("xy_goal_tolerance", &Params::xy_goal_tolerance, 0.0, 10.0, "m",
              "Distance to the goal at which the planner stops and turns in place."),
      S::real("yaw_goal_tolerance", &Params::yaw_goal_tolerance, 0.0, 3.2, "rad",
              "Yaw error accepted at the goal."),
      S::flag("latch_xy_goal_tolerance", &Params::latch_xy_goal_tolerance,
              "Once the goal position is reached, only rotate, even if the robot drifts out."),
      S::real("trans_stopped_vel", &Params::trans_stopped_vel, 0.0, 10.0, "m/s",
              "Below this translational speed the robot counts as stopped."),
      S::real("theta_stopped_vel", &Params::theta_stopped_vel, 0.0, 10.0, "rad/s",
              "Below this rotational speed the robot counts as stopped."),
      S::real("sim_time", &Params::sim_time, 0.05, 10.0, "s",
              "How far ahead each velocity sample is simulated."),
      S::real("sim_granularity", &Params::sim_granularity, 0.001, 1.0, "m",
              "Largest distance between two simulated poses."),
      S::real("angular_sim_granularity", &Params::angular_sim_granularity, 0.001, 3.2, "rad",
              "Largest rotation between two simulated poses."),
      S::integer("vx_samples", &Params::vx_samples, 1, 100, "",
                 "Number of forward speeds sampled across the window."),
      S::integer("vth_samples", &Params::vth_samples, 1, 200, "",
                 "Number of rotational speeds sampled across the window."),
      S::real("path_distance_bias", &Params::path_distance_bias, 0.0, 1000.0, "1/m",
              "Weight of the distance from the trajectory end to the global plan."),
      S::real("goal_distance_bias", &Params::goal_distance_bias, 0.0, 1000.0, "1/m",
              "Weight of the distance from the trajectory end to the local goal."),
      S::real("occdist_scale", &Params::occdist_scale, 0.0, 1000.0, "",
              "Weight of the largest costmap cost under the footprint."),
      S::real("twirling_scale", &Params::twirling_scale, 0.0, 1000.0, "s/rad",
              "Weight of |omega|; 0 disables the twirling critic."),
      S::real("forward_point_distance", &Params::forward_point_distance, 0.0, 5.0, "m",
              "Distance ahead of the robot of the point scored for heading and alignment."),
      S::real("cheat_factor", &Params::cheat_factor, 0.0, 100.0, "",
              "Alignment is ignored within sqrt(cheat_factor) forward point distances of the "
              "local goal."),
      S::real("scaling_speed", &Params::scaling_speed, 0.0, 10.0, "m/s",
              "Above this speed the footprint grows for the obstacle check."),
      S::real("max_scaling_factor", &Params::max_scaling_factor, 0.0, 10.0, "",
              "Relative footprint growth at max_vel_trans."),
      S::flag("sum_scores", &Params::sum_scores,
              "Sum the obstacle cost over the trajectory instead of taking its maximum."),
      S::real("oscillation_reset_dist", &Params::oscillation_reset_dist, 0.0, 10.0, "m",
              "Travel needed before a direction reversal is allowed again."),
      S::real("oscillation_reset_angle", &Params::oscillation_reset_angle, 0.0, 6.3, "rad",
              "Rotation needed before a turn reversal is allowed again."),
      S::real("footprint_padding", &Params::footprint_padding, 0.0, 1.0, "m",
              "costmap_2d padding added to each coordinate of the robot's 16-gon footprint."),
  };
  return schema;
}

Dwa::Dwa(const mrpb_robot& robot, const mrpb::Host& host) : host_(host), planner_(robot) {
  planner_.collectGeometry(&geometry_);
}

void Dwa::reset(std::uint64_t) { planner_.reset(); }

void Dwa::setGlobalPath(const mrpb_path_view& path) { planner_.setPlan({path.poses, path.count}); }

mrpb_status Dwa::plan(const mrpb_observation& obs, mrpb_command& cmd) {
  const PlanOutcome out = planner_.plan(obs, params);
  if (geometry_.enabled()) keepChosen(out);
  stats_[StatSlot::kMode] = static_cast<double>(out.mode);
  stats_[StatSlot::kSamples] = out.samples;
  stats_[StatSlot::kGenerated] = out.selection.generated;
  stats_[StatSlot::kValidSamples] = out.selection.valid;
  stats_[StatSlot::kBestCost] = out.best_cost;
  if (!out.ok) throw mrpb::NoCommand(out.reason);
  cmd.velocity = out.command;
  return MRPB_STATUS_OK;
}

void Dwa::keepChosen(const PlanOutcome& out) {
  auto& plan = geometry_.item("local_plan", MRPB_GEOMETRY_POLYLINES, MRPB_STYLE_REFERENCE);
  for (const mrpb_pose2& p : planner_.localPlan()) plan.add(p.x, p.y);
  if (out.mode != Mode::kSampling || !out.ok) return;
  auto& best = geometry_.item("best", MRPB_GEOMETRY_POLYLINES, MRPB_STYLE_CHOSEN);
  for (const mrpb_pose2& p : planner_.bestTrajectory().poses) best.add(p.x, p.y);
}

}  // namespace mrpb::dwa
