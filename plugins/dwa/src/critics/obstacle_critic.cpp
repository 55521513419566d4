#include "mrpb/dwa/critics/obstacle_critic.hpp"

#include <algorithm>
#include <cmath>

namespace mrpb::dwa {

double ObstacleCritic::scalingFactor(const mrpb_twist2& v, const Settings& s) {
  const double vmag = std::hypot(v.vx, v.vy);
  if (vmag <= s.scaling_speed) return 1.0;
  return s.max_scaling_factor * (vmag - s.scaling_speed) / (s.max_vel_trans - s.scaling_speed) +
         1.0;
}

double ObstacleCritic::score(const Trajectory& traj) const {
  const double scale = scalingFactor(traj.velocity, settings_);
  double cost = 0.0;
  for (const mrpb_pose2& p : traj.poses) {
    const double edges = footprintCost(*map_, p.x, p.y, p.theta, scale, footprint_);
    if (edges < 0.0) return kFootprintInCollision;
    int mx, my;
    if (!map_->worldToMap(p.x, p.y, mx, my)) return kOffMap;
    // The centre cell counts too: the rasterised edges never see the polygon's interior.
    const double here = std::max(edges, static_cast<double>(map_->cost(mx, my)));
    cost = settings_.sum_scores ? cost + here : std::max(cost, here);
  }
  return cost;
}

}  // namespace mrpb::dwa
