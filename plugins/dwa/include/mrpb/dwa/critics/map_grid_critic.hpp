// Distance-to-plan and distance-to-goal terms (base_local_planner MapGridCostFunction with
// aggregation Last): the grid value under the last pose, optionally shifted forward along the
// heading. Every pose is checked: off the map rejects (-4); with stop_on_failure an obstacle
// (-3) or unreachable (-2) cell does too.
#pragma once

#include "mrpb/dwa/critics/trajectory_critic.hpp"
#include "mrpb/dwa/map_grid.hpp"

namespace mrpb::dwa {

class MapGridCritic : public TrajectoryCritic {
 public:
  static constexpr double kOffMap = -4.0;
  static constexpr double kObstacle = -3.0;
  static constexpr double kUnreachable = -2.0;

  MapGridCritic(const MapGrid* grid, bool stop_on_failure)
      : grid_(grid), stop_on_failure_(stop_on_failure) {}
  void setCostmap(const mrpb::plugin::CostmapView* map) { map_ = map; }
  void setXShift(double xshift) { xshift_ = xshift; }  // m, forward along each pose's heading

  double score(const Trajectory& traj) const override;

 private:
  const MapGrid* grid_;
  bool stop_on_failure_;
  double xshift_ = 0.0;
  const mrpb::plugin::CostmapView* map_ = nullptr;
};

}  // namespace mrpb::dwa
