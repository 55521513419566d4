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

void ObstacleCritic::setFootprint(std::vector<Point2> footprint) {
  footprint_ = std::move(footprint);
  circumradius_ = 0.0;
  for (const Point2& p : footprint_) circumradius_ = std::max(circumradius_, std::hypot(p.x, p.y));
}

bool ObstacleCritic::surelyFree(const mrpb_pose2& p, double scale) const {
  if (footprint_.size() < 3) return false;
  // The margin absorbs rounding in the vertex placement; Bresenham cells stay inside the box
  // of their end cells.
  const double r = scale * circumradius_ + 1e-9;
  int x0, y0, x1, y1;
  return map_->worldToMap(p.x - r, p.y - r, x0, y0) && map_->worldToMap(p.x + r, p.y + r, x1, y1) &&
         index_.nonFree(x0, y0, x1, y1) == 0;
}

double ObstacleCritic::score(const Trajectory& traj) const {
  const double scale = scalingFactor(traj.velocity, settings_);
  double cost = 0.0;
  for (std::size_t i = 0; i < traj.poses.size(); ++i) {
    const mrpb_pose2& p = traj.poses[i];
    if (surelyFree(p, scale)) continue;  // adds 0 to a sum, never raises a maximum
    const double edges =
        footprintCost(*map_, p.x, p.y, traj.cos_theta[i], traj.sin_theta[i], scale, footprint_);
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
