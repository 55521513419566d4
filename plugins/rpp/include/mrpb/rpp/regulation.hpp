// The geometry and the speed regulations of Regulated Pure Pursuit, as pure functions.
#pragma once

#include <vector>

#include "mrpb/planner.h"
#include "mrpb/rpp/params.hpp"

namespace mrpb::rpp {

struct Point {
  double x, y;
};

// The plan in the robot's frame (x ahead, y to the left).
std::vector<Point> toRobotFrame(const mrpb_path_view& plan, const mrpb_pose2& pose);

// |v| * lookahead_time clamped to [min, max] when velocity scaled, else lookahead_dist.
double lookaheadDistance(const Params& p, double speed);

// The point of the path (robot frame) where it first leaves the circle of radius `lookahead`
// around the robot, interpolated on the segment that crosses it; the path's end when it never
// does, its start when the path begins outside the circle.
Point carrot(const std::vector<Point>& path, double lookahead);

// Curvature of the arc from the robot through the carrot: 2 y / (x^2 + y^2); 0 at the robot.
double curvature(const Point& carrot);

// The speed scaled by r / min_radius on arcs tighter than min_radius.
double curvatureConstraint(double speed, double curvature, double min_radius);
// The speed scaled by gain * clearance / cost_scaling_dist when the robot's centre is closer
// than cost_scaling_dist to an obstacle.
double proximityConstraint(double speed, double clearance, const Params& p);
// Near the path's end (remaining length below approach_velocity_scaling_dist), the speed
// scaled by the straight distance to the end over that distance, but at least
// min_approach_linear_velocity (and never above the speed given).
double approachConstraint(double speed, double remaining_length, double distance_to_end,
                          const Params& p);

// The regulated forward speed for an arc of `curvature` (all of the above, Nav2's order).
double regulatedSpeed(const Params& p, double max_speed, double curvature, double clearance,
                      double remaining_length, double distance_to_end);

// Turning in place toward `angle` (rad, signed): the turn speed, within the angular
// acceleration of one period from `omega`, slow enough to stop on the heading (within the
// deceleration, and not past it within one period).
double rotateToHeading(double angle, double omega, double max_speed, double acc, double period);

// Length of a polyline.
double pathLength(const std::vector<Point>& path);

}  // namespace mrpb::rpp
