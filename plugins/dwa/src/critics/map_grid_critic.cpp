#include "mrpb/dwa/critics/map_grid_critic.hpp"

#include <cmath>

namespace mrpb::dwa {

double MapGridCritic::score(const Trajectory& traj) const {
  double cost = 0.0;
  for (const mrpb_pose2& p : traj.poses) {
    double px = p.x, py = p.y;
    if (xshift_ != 0.0) {
      px += xshift_ * std::cos(p.theta);
      py += xshift_ * std::sin(p.theta);
    }
    int mx, my;
    if (!map_->worldToMap(px, py, mx, my)) return kOffMap;
    const double d = grid_->at(mx, my);
    if (stop_on_failure_) {
      if (d == grid_->obstacleCosts()) return kObstacle;
      if (d == grid_->unreachableCellCosts()) return kUnreachable;
    }
    cost = d;
  }
  return cost;
}

}  // namespace mrpb::dwa
