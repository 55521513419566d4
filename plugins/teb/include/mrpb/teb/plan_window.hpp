// The part of the global plan the band follows (teb_local_planner_ros.cpp: pruneGlobalPlan,
// transformGlobalPlan, estimateLocalGoalOrientation, updateViaPointsContainer).
#pragma once

#include <vector>

#include "mrpb/geometry.hpp"

namespace mrpb::teb {

struct PlanWindowDef {
  double max_lookahead_dist = 3.0;  // m, max_global_plan_lookahead_dist (<= 0: unlimited)
  double costmap_half_size = 2.75;  // m, the larger half-extent of the local costmap
  bool overwrite_orientation = true;
};

struct PlanWindow {
  std::vector<Pose2> poses;  // front() is the robot pose, back() the local goal
  bool reaches_plan_end = false;
};

// Drops, in place, the poses before the first one within prune_distance of the robot; leaves the
// plan unchanged when no pose is that close. TEB's pruneGlobalPlan.
void prunePlan(std::vector<Pose2>& plan, const Pose2& robot, double prune_distance);

// The window of `plan` from the pose nearest the robot, within 0.85 of the costmap half-size and
// up to max_lookahead_dist of length; its start is replaced by the robot pose and its goal yaw
// set as TEB does. `plan` must not be empty.
PlanWindow planWindow(const std::vector<Pose2>& plan, const Pose2& robot, const PlanWindowDef& def);

// Points of the window spaced at least `separation` apart (none when separation <= 0).
std::vector<Vec2> viaPoints(const std::vector<Pose2>& window, double separation);

}  // namespace mrpb::teb
