// Every parameter of the timed-elastic-band formulation, with the values the MRPB repository ran
// (mrpb/params/teb_local_planner_params.yaml) as defaults. Names follow teb_local_planner.
// Units SI, angles in rad, times in s.
#pragma once

namespace mrpb::teb {

struct TebConfig {
  // Band timing.
  bool teb_autosize = true;
  double dt_ref = 0.3;         // s, desired time between poses
  double dt_hysteresis = 0.1;  // s, autoResize dead band around dt_ref
  int min_samples = 3;
  int max_samples = 500;
  double dt_min = 1e-3;  // s, lower bound on every interval (not in TEB: keeps v = ds/dt finite)

  // Plan window and initialisation.
  bool global_plan_overwrite_orientation = true;
  bool allow_init_with_backwards_motion = false;
  double max_global_plan_lookahead_dist = 3.0;  // m
  double global_plan_prune_distance = 1.0;      // m
  double global_plan_viapoint_sep = -1.0;       // m, <= 0 disables via-points
  bool exact_arc_length = false;
  double force_reinit_new_goal_dist = 1.0;      // m
  double force_reinit_new_goal_angular = 0.78;  // rad
  int feasibility_check_no_poses = 5;
  int control_look_ahead_poses = 1;
  int prevent_look_ahead_poses_near_goal = 0;

  // Robot (TEB's own limits; the MRPB file's values, below the paper's Table I for
  // max_vel_theta and acc_lim_x).
  double max_vel_x = 0.55;           // m/s
  double max_vel_x_backwards = 0.2;  // m/s
  double max_vel_theta = 0.3;        // rad/s
  double max_vel_trans = 0.0;        // m/s, 0 = max_vel_x
  double acc_lim_x = 0.3;            // m/s^2
  double acc_lim_theta = 0.5;        // rad/s^2
  bool use_proportional_saturation = false;

  // Obstacles (footprint model: point).
  double min_obstacle_dist = 0.4;  // m
  double inflation_dist = 0.6;     // m
  bool include_costmap_obstacles = true;
  double costmap_obstacles_behind_robot_dist = 1.5;  // m
  int obstacle_poses_affected = 15;                  // legacy association only; kept for the schema
  double obstacle_association_force_inclusion_factor = 1.5;
  double obstacle_association_cutoff_factor = 5.0;
  bool include_dynamic_obstacles = true;
  double dynamic_obstacle_inflation_dist = 0.6;  // m

  // Optimisation.
  int no_inner_iterations = 5;
  int no_outer_iterations = 4;
  double penalty_epsilon = 0.1;
  double obstacle_cost_exponent = 4.0;
  double weight_max_vel_x = 2.0;
  double weight_max_vel_theta = 1.0;
  double weight_acc_lim_x = 1.0;
  double weight_acc_lim_theta = 1.0;
  double weight_kinematics_nh = 1000.0;
  double weight_kinematics_forward_drive = 1.0;
  double weight_optimaltime = 1.0;
  double weight_shortest_path = 0.0;
  double weight_obstacle = 50.0;
  double weight_inflation = 0.2;
  double weight_dynamic_obstacle = 10.0;
  double weight_dynamic_obstacle_inflation = 0.2;
  double weight_viapoint = 1.0;
  double weight_prefer_rotdir = 50.0;  // TEB's default; MRPB's file leaves it
  double weight_adapt_factor = 2.0;

  // Oscillation recovery: while the robot dithers, prefer its turning direction.
  bool oscillation_recovery = true;
  double oscillation_v_eps = 0.1;                   // of max_vel_x, mean over the filter window
  double oscillation_omega_eps = 0.1;               // of max_vel_theta
  double oscillation_recovery_min_duration = 10.0;  // s
  double oscillation_filter_duration = 10.0;        // s

  // Goal.
  double xy_goal_tolerance = 0.2;   // m
  double yaw_goal_tolerance = 0.1;  // rad
  bool free_goal_vel = false;
  double trans_stopped_vel = 0.1;  // m/s, "stopped" test of the goal check
  double theta_stopped_vel = 0.1;  // rad/s

  // Statistics (not in TEB).
  bool stats_objective_gap = false;  // a reference solve of each call's last round
};

}  // namespace mrpb::teb
