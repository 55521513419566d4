// The local path a planner tracks, and the choice of its goal on the global path.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "mrpb/ompl_local/clearance_checker.hpp"
#include "mrpb/planner.h"

namespace mrpb::ompl_local {

struct PathPoint {
  double x = 0.0, y = 0.0, theta = 0.0;
  bool reverse = false;  // the robot drives backwards from this point to the next
};

struct LocalGoal {
  mrpb_pose2 pose{};
  bool is_final = false;  // the global path's last pose: the robot must stop there
};

struct LocalGoalDef {
  double lookahead = 2.0;      // m of arc length along the global path
  double window_margin = 0.2;  // m kept between the goal and the local window's edge
};

// The lookahead pose: the first path pose at `lookahead` arc length, or the last one before
// the path leaves the window shrunk by the margin, whichever comes first. A blocked pose is
// replaced by the nearest valid one before it, then after it; nullopt when none is valid.
std::optional<LocalGoal> selectLocalGoal(std::span<const mrpb_pose2> path,
                                         const ClearanceChecker& checker, const LocalGoalDef& def);

// Whether the path, from the point nearest (x, y) on, is still valid, checked at `step`.
bool isPathValidAhead(std::span<const PathPoint> path, double x, double y,
                      const ClearanceChecker& checker, double step);

// Index of the path point (or pose) nearest (x, y); 0 for an empty path.
std::size_t nearestIndex(std::span<const PathPoint> path, double x, double y);
std::size_t nearestIndex(std::span<const mrpb_pose2> path, double x, double y);

}  // namespace mrpb::ompl_local
