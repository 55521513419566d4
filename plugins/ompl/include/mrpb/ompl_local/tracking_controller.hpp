// Regulated pure pursuit (Macenski et al., 2023) for a local path, with reversing at cusps,
// final-heading alignment at the goal, and commands kept inside the robot's velocity limits and
// the acceleration window reachable from the measured velocity within one control period.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "mrpb/ompl_local/local_path.hpp"
#include "mrpb/ompl_local/unicycle.hpp"

namespace mrpb::ompl_local {

struct TrackingDef {
  double lookahead_time = 1.0;         // s: lookahead distance = |v| * this, then clamped
  double min_lookahead = 0.3;          // m
  double max_lookahead = 0.9;          // m
  double rotate_in_place_angle = 0.8;  // rad: beyond this bearing error, turn on the spot
  double heading_gain = 2.0;           // 1/s: omega = gain * heading error when turning in place
  double regulation_radius = 0.9;      // m: on tighter curves speed scales with the radius
  double proximity_distance = 0.25;    // m of free clearance below which speed scales down
  double min_proximity_scale = 0.3;    // lowest speed factor from proximity
  double approach_decel = 0.5;         // m/s^2 planned deceleration toward a stop (goal, cusp)
  double min_approach_speed = 0.05;    // m/s: slowest speed while still approaching a stop
  double goal_xy_tolerance = 0.1;      // m: within this of the final goal, align the heading
  double yaw_tolerance = 0.05;         // rad: final heading error that counts as aligned
  double cusp_tolerance = 0.08;        // m: distance at which a cusp counts as reached
};

class TrackingController {
 public:
  TrackingController(const VelocityLimits& limits, double control_period, const TrackingDef& def)
      : limits_(limits), period_(control_period), def_(def) {}

  void setDef(const TrackingDef& def) { def_ = def; }
  // A new path to follow; `ends_at_goal` asks for a stop and heading alignment at its end,
  // toward `goal_yaw`.
  void setPath(std::vector<PathPoint> path, bool ends_at_goal, double goal_yaw);
  const std::vector<PathPoint>& path() const { return path_; }

  // The command for this period. `free_clearance` is the clearance beyond the robot radius at
  // the robot (m), for proximity slow-down. With a checker, the pursuit arc to the lookahead
  // point must be valid: the lookahead point moves back along the path toward the robot until
  // it is, since pure pursuit cuts a corner by up to the lookahead's sagitta and a path only
  // keeps the checker's clearance.
  mrpb_twist2 command(const mrpb_pose2& pose, const mrpb_twist2& measured, double free_clearance,
                      const ClearanceChecker* checker = nullptr);

  // The acceleration window reachable from `measured` in one period, intersected with the
  // velocity limits, applied to a desired twist.
  mrpb_twist2 limit(const mrpb_twist2& desired, const mrpb_twist2& measured) const;

 private:
  std::size_t segmentEnd() const;  // index of the next cusp or of the last point
  void advanceProgress(const mrpb_pose2& pose);
  double remainingLength(std::size_t from, std::size_t to) const;
  mrpb_twist2 alignHeading(const mrpb_pose2& pose, const mrpb_twist2& measured, double yaw) const;
  mrpb_twist2 pursue(const mrpb_pose2& pose, const mrpb_twist2& measured, double free_clearance,
                     const ClearanceChecker* checker);

  VelocityLimits limits_;
  double period_;
  TrackingDef def_;
  std::vector<PathPoint> path_;
  bool ends_at_goal_ = false;
  double goal_yaw_ = 0.0;
  std::size_t progress_ = 0;  // index of the nearest point reached so far (never goes back)
};

}  // namespace mrpb::ompl_local
