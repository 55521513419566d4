# The MRPB 1.0 paper's setup (section V-A and Table I): the common limits set equal for every
# planner, the 0.17 m robot, d_safe 0.34 m, local planning in a 5.5 x 5.5 m map at 0.1 m, and
# move_base's supervision as MRPB's launch file ran it. Each planner keeps the parameters of
# MRPB's repository files (their compiled defaults) where Table I says nothing.
name: paper
description: MRPB 1.0 as the paper states it (Table I limits for every planner, 0.1 m local map)
robot: {radius: 0.17, max_vx: 0.55, min_vx: -0.2, max_omega: 1.0, acc_vx: 2.5, acc_omega: 3.2}
costmaps:
  local_resolution: 0.1
  robot_radius: 0.17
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
  dwa: {max_vel_x: 0.55, min_vel_x: -0.2, max_vel_theta: 1.0, acc_lim_x: 2.5, acc_lim_theta: 3.2}
  teb_ipopt: &teb_table_1
    max_vel_x: 0.55
    max_vel_x_backwards: 0.2
    max_vel_theta: 1.0
    acc_lim_x: 2.5
    acc_lim_theta: 3.2
  teb_nlopt: *teb_table_1
  teb_ompl: *teb_table_1
