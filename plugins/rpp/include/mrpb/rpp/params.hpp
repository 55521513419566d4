// The Regulated Pure Pursuit planner's parameters: Nav2's, with its defaults adapted to the
// MRPB robot (docs/planners/rpp.md lists each change).
#pragma once

namespace mrpb::rpp {

struct Params {
  bool use_velocity_scaled_lookahead_dist = true;
  bool use_rotate_to_heading = true;
  bool use_regulated_linear_velocity_scaling = true;
  bool use_cost_regulated_linear_velocity_scaling = true;
  bool use_collision_detection = true;
  double max_linear_vel = 0.55;  // m/s, further capped by the robot's limit
  double lookahead_dist = 0.6;   // m, when the lookahead is not velocity scaled
  double min_lookahead_dist = 0.3;
  double max_lookahead_dist = 0.9;
  double lookahead_time = 1.5;                 // s
  double rotate_to_heading_angular_vel = 1.0;  // rad/s, further capped by the robot's limit
  double rotate_to_heading_min_angle = 0.785;  // rad
  double goal_dist_tolerance = 0.15;           // m: from here on, turn to the goal's yaw
  double min_approach_linear_velocity = 0.05;
  double approach_velocity_scaling_dist = 0.6;
  double regulated_linear_scaling_min_radius = 0.9;
  double regulated_linear_scaling_min_speed = 0.25;
  double cost_scaling_dist = 0.6;
  double cost_scaling_gain = 1.0;
  double max_allowed_time_to_collision_up_to_carrot = 1.0;  // s
};

}  // namespace mrpb::rpp
