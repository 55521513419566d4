// What every critic sees of one optimiser iteration, and the costs they add to.
#pragma once

#include <optional>
#include <vector>

#include "mrpb/mppi/local_map.hpp"
#include "mrpb/mppi/local_path.hpp"
#include "mrpb/mppi/rollouts.hpp"
#include "mrpb/planner.h"

namespace mrpb::mppi {

class CriticData {
 public:
  CriticData(const Rollouts& batch, const LocalPath& local_path, const LocalMap& local_map,
             const mrpb_pose2& robot_pose, const mrpb_pose2& goal_pose, const Limits& robot_limits,
             float model_dt, Eigen::ArrayXf& batch_costs)
      : rollouts(batch),
        path(local_path),
        map(local_map),
        pose(robot_pose),
        goal(goal_pose),
        limits(robot_limits),
        dt(model_dt),
        costs(batch_costs) {}

  const Rollouts& rollouts;
  const LocalPath& path;
  const LocalMap& map;
  mrpb_pose2 pose;  // the robot's
  mrpb_pose2 goal;  // the episode's
  Limits limits;
  float dt;               // model time step, s
  Eigen::ArrayXf& costs;  // one per rollout; critics add to it
  bool fail = false;      // set by a collision critic when every rollout collides

  // The furthest path index that any rollout's end is nearest to, each rollout searching only
  // the path points within its own arc length. Computed once, on first use.
  int furthestReached();
  // Per path point but the last: false where the inflated cost is lethal or inscribed (a
  // dynamic obstacle on the path) or off the map; unknown cells count as free, the costmaps
  // tracking unknown space. Computed once, on first use.
  const std::vector<bool>& pathValid();

 private:
  std::optional<int> furthest_;
  std::optional<std::vector<bool>> path_valid_;
};

}  // namespace mrpb::mppi
