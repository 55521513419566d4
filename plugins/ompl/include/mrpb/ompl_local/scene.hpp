// What both OMPL planners derive from one observation: the distance field of the local
// costmap, the clearance checker and the local goal on the global path.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "mrpb/ompl_local/clearance_checker.hpp"
#include "mrpb/ompl_local/local_path.hpp"
#include "mrpb/planner.hpp"
#include "mrpb/plugin/distance_field.hpp"

namespace mrpb::ompl_local {

struct SceneDef : LocalGoalDef, ObstacleRuleDef {
  double clearance_margin = 0.01;  // m of clearance required beyond the robot radius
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
  // The global path the goal was chosen on (the observation's or the stored one); borrowed.
  std::span<const mrpb_pose2> globalPath() const { return path_; }
  // Clearance beyond the robot radius at the robot, m.
  double freeClearance() const { return free_clearance_; }

 private:
  DistanceField field_;
  ClearanceChecker checker_{field_, 0.0};
  LocalGoal goal_;
  std::span<const mrpb_pose2> path_;
  double free_clearance_ = 0.0;
};

// The schema entries the planners share, for a Params type deriving from SceneDef; `key` is a
// string literal (the schema keeps the pointer).
template <class P>
struct SceneEntries {
  using S = ParamSchema<P>;
  static typename S::Entry lookahead(const char* key = "lookahead") {
    return S::real(key, &P::lookahead, 0.1, 10.0, "m",
                   "Arc length along the global path to the local goal (capped by the window).");
  }
  static typename S::Entry windowMargin(const char* key = "window_margin") {
    return S::real(key, &P::window_margin, 0.0, 2.0, "m",
                   "Distance the local goal keeps from the edge of the local costmap.");
  }
  static typename S::Entry clearanceMargin(const char* key = "clearance_margin") {
    return S::real(key, &P::clearance_margin, 0.0, 1.0, "m",
                   "Clearance a valid state needs beyond the robot radius.");
  }
  static typename S::Entry unknownIsObstacle(const char* key = "unknown_is_obstacle") {
    return S::flag(key, &P::unknown_is_obstacle,
                   "Whether unknown (255) costmap cells are obstacles.");
  }
  static typename S::Entry lethalThreshold(const char* key = "lethal_threshold") {
    return S::integer(key, &P::lethal_threshold, 1, 254, "",
                      "Costmap values at or above this (except 255) are obstacles.");
  }
};

}  // namespace mrpb::ompl_local
