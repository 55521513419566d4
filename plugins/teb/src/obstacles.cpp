#include "mrpb/teb/obstacles.hpp"

#include <cmath>
#include <limits>

#include "mrpb/plugin/costmap_view.hpp"

namespace mrpb::teb {

std::vector<Vec2> costmapObstacles(const mrpb_costmap_view& costmap, const Pose2& robot,
                                   double behind_robot_dist) {
  const plugin::CostmapView map(costmap);
  const double hx = std::cos(robot.theta), hy = std::sin(robot.theta);
  const double behind_sq = behind_robot_dist * behind_robot_dist;
  std::vector<Vec2> obstacles;
  for (int j = 0; j < map.height() - 1; ++j) {
    for (int i = 0; i < map.width() - 1; ++i) {
      if (map.cost(i, j) != MRPB_COST_LETHAL) continue;
      const Vec2 o{map.mapToWorldX(i), map.mapToWorldY(j)};
      const double dx = o.x - robot.x, dy = o.y - robot.y;
      if (dx * hx + dy * hy < 0.0 && dx * dx + dy * dy > behind_sq) continue;
      obstacles.push_back(o);
    }
  }
  return obstacles;
}

std::vector<ObstacleLink> associateObstacles(const Band& band, std::span<const Vec2> obstacles,
                                             const AssociationDef& def) {
  const double force_sq = std::pow(def.min_obstacle_dist * def.force_inclusion_factor, 2);
  const double cutoff_sq = std::pow(def.min_obstacle_dist * def.cutoff_factor, 2);
  std::vector<ObstacleLink> links;
  for (int i = 1; i < band.size() - 1; ++i) {
    const Pose2& p = band.poses[i];
    const double hx = std::cos(p.theta), hy = std::sin(p.theta);
    double left_sq = std::numeric_limits<double>::max(), right_sq = left_sq;
    int left = -1, right = -1;
    for (int k = 0; k < static_cast<int>(obstacles.size()); ++k) {
      const double dx = obstacles[k].x - p.x, dy = obstacles[k].y - p.y;
      const double d_sq = dx * dx + dy * dy;
      if (d_sq < force_sq) {
        links.push_back({i, k});
      } else if (d_sq <= cutoff_sq) {
        const bool is_left = hx * dy - hy * dx > 0.0;
        double& best = is_left ? left_sq : right_sq;
        if (d_sq < best) {
          best = d_sq;
          (is_left ? left : right) = k;
        }
      }
    }
    if (left >= 0) links.push_back({i, left});
    if (right >= 0) links.push_back({i, right});
  }
  return links;
}

}  // namespace mrpb::teb
