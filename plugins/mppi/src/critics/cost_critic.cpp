#include "mrpb/mppi/critics/cost_critic.hpp"

namespace mrpb::mppi {

void CostCritic::score(CriticData& data) const {
  const Rollouts& r = data.rollouts;
  const bool near_goal = data.path.length < p_.cost_near_goal_distance;
  const int step = p_.cost_point_step, points = (r.steps() - 1) / step + 1;
  const float critical = static_cast<float>(p_.cost_critical_cost);
  const float collision = static_cast<float>(p_.cost_collision_cost);
  const float scale = static_cast<float>(p_.cost_weight / 254.0) / static_cast<float>(points);
  bool all_collide = true;
  for (int k = 0; k < r.batch(); ++k) {
    float cost = 0.0f;
    bool collides = false;
    for (int j = 0; j < r.steps() && !collides; j += step) {
      const std::uint8_t cell = data.map.costAt(r.x(k, j), r.y(k, j));
      if (cell == MRPB_COST_FREE) continue;
      // A circular robot touches an obstacle exactly where its centre is on an inscribed cell;
      // unknown space is no collision, the costmaps tracking it.
      collides = cell == MRPB_COST_LETHAL || cell == MRPB_COST_INSCRIBED;
      if (collides) {
        cost = collision;
      } else if (cell >= p_.cost_near_collision_cost) {
        cost += critical;
      } else if (!near_goal) {
        cost += cell;
      }
    }
    all_collide = all_collide && collides;
    data.costs[k] += cost * scale;
  }
  data.fail = data.fail || all_collide;
}

}  // namespace mrpb::mppi
