// The DWA planner's parameters. Names are dwa_local_planner's; defaults are the values the MRPB
// repository ran with (dwa_local_planner_params.yaml), ROS defaults where MRPB sets none.
#pragma once

namespace mrpb::dwa {

struct Params {
  // Velocity limits (base_local_planner LocalPlannerLimits), m/s and rad/s.
  double max_vel_trans = 0.55;
  double min_vel_trans = 0.1;
  double max_vel_x = 0.55;
  double min_vel_x = 0.0;
  double max_vel_theta = 1.0;
  double min_vel_theta = 0.4;
  // Acceleration limits, m/s^2 and rad/s^2.
  double acc_lim_x = 2.5;
  double acc_lim_theta = 3.2;
  // Goal handling.
  double xy_goal_tolerance = 0.2;
  double yaw_goal_tolerance = 0.1;
  bool latch_xy_goal_tolerance = true;
  double trans_stopped_vel = 0.1;
  double theta_stopped_vel = 0.1;
  // Forward simulation.
  double sim_time = 1.7;
  double sim_granularity = 0.025;
  double angular_sim_granularity = 0.1;
  int vx_samples = 3;
  int vth_samples = 20;
  // Scoring (the bias weights are multiplied by the costmap resolution, as DWA does).
  double path_distance_bias = 32.0;
  double goal_distance_bias = 20.0;
  double occdist_scale = 0.02;
  double twirling_scale = 0.0;
  double forward_point_distance = 0.325;
  double cheat_factor = 1.0;
  double scaling_speed = 0.25;
  double max_scaling_factor = 0.2;
  bool sum_scores = false;
  // Oscillation suppression.
  double oscillation_reset_dist = 0.05;
  double oscillation_reset_angle = 0.2;
  // costmap_2d footprint_padding applied to the robot's 16-gon, m.
  double footprint_padding = 0.01;
};

}  // namespace mrpb::dwa
