#include "mrpb/dwa/critics/map_grid_critic.hpp"

namespace mrpb::dwa {

double MapGridCritic::score(const Trajectory& traj) const {
  double cost = 0.0;
  for (std::size_t i = 0; i < traj.poses.size(); ++i) {
    double px = traj.poses[i].x, py = traj.poses[i].y;
    if (xshift_ != 0.0) {
      px += xshift_ * traj.cos_theta[i];
      py += xshift_ * traj.sin_theta[i];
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
