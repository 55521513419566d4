# MRPB's repository as it is: the parameter files it ran move_base with (params/*.yaml) and its
# launch file's supervision. The costmaps' footprint is the files' 0.25 m (+ 0.01 m padding),
# the local map 0.05 m; DWA never reverses (min_vel_x 0); TEB turns at 0.3 rad/s and accelerates
# at 0.3 m/s^2 and 0.5 rad/s^2. The simulated robot stays the paper's 0.17 m disc.
name: mrpb-files
description: MRPB's repository parameter files as they are (0.25 m costmap footprint, 0.05 m local map)
robot: {radius: 0.17, max_vx: 0.55, min_vx: -0.2, max_omega: 1.0, acc_vx: 2.5, acc_omega: 3.2}
costmaps:
  local_resolution: 0.05
  robot_radius: 0.25
  inflation_radius: 0.5
  cost_scaling_factor: 10.0
metrics: {safe_distance: 0.34}
supervision:
  controller_patience: 15
  planner_patience: 5
  recoveries: [conservative_reset, rotate, aggressive_reset]
  conservative_reset_distance: 3.0
  no_progress_timeout: 60
planners:
  dwa: {max_vel_x: 0.55, min_vel_x: 0.0, max_vel_theta: 1.0, acc_lim_x: 2.5, acc_lim_theta: 3.2}
  teb_ipopt: &teb_files
    max_vel_x: 0.55
    max_vel_x_backwards: 0.2
    max_vel_theta: 0.3
    acc_lim_x: 0.3
    acc_lim_theta: 0.5
  teb_nlopt: *teb_files
  teb_ompl: *teb_files
