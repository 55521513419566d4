// What both OMPL planners derive from one observation: the distance field of the local
// costmap, the clearance checker and the local goal on the global path.
#pragma once

#include <optional>
#include <vector>

#include "mrpb/ompl_local/clearance_checker.hpp"
#include "mrpb/ompl_local/distance_field.hpp"
#include "mrpb/ompl_local/local_path.hpp"
#include "mrpb/planner.hpp"

namespace mrpb::ompl_local {

struct SceneDef : LocalGoalDef, ObstacleRuleDef {
  double clearance_margin = 0.02;  // m of clearance required beyond the robot radius
};

class Scene {
 public:
  // Builds the field, the checker and the goal. A robot that already sits closer to an
  // obstacle than radius + margin is allowed its current clearance (minus 1 cm), so that it
  // can still drive away. Throws mrpb::NoCommand without a global path or a reachable goal.
  Scene(const mrpb_observation& obs, const std::vector<mrpb_pose2>& stored_path,
        double robot_radius, const SceneDef& def);
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  const DistanceField& field() const { return field_; }
  const ClearanceChecker& checker() const { return checker_; }
  const LocalGoal& goal() const { return goal_; }
  // Clearance beyond the robot radius at the robot, m.
  double freeClearance() const { return free_clearance_; }

 private:
  DistanceField field_;
  ClearanceChecker checker_{field_, 0.0};
  LocalGoal goal_;
  double free_clearance_ = 0.0;
};

// The schema entries both planners share, for a Params type deriving from SceneDef.
template <class P>
struct SceneEntries {
  using S = ParamSchema<P>;
  static typename S::Entry lookahead() {
    return S::real("lookahead", &P::lookahead, 0.1, 10.0, "m",
                   "Arc length along the global path to the local goal (capped by the window).");
  }
  static typename S::Entry windowMargin() {
    return S::real("window_margin", &P::window_margin, 0.0, 2.0, "m",
                   "Distance the local goal keeps from the edge of the local costmap.");
  }
  static typename S::Entry clearanceMargin() {
    return S::real("clearance_margin", &P::clearance_margin, 0.0, 1.0, "m",
                   "Clearance a valid state needs beyond the robot radius.");
  }
  static typename S::Entry unknownIsObstacle() {
    return S::flag("unknown_is_obstacle", &P::unknown_is_obstacle,
                   "Whether unknown (255) costmap cells are obstacles.");
  }
  static typename S::Entry lethalThreshold() {
    return S::integer("lethal_threshold", &P::lethal_threshold, 1, 254, "",
                      "Costmap values at or above this (except 255) are obstacles.");
  }
};

}  // namespace mrpb::ompl_local
