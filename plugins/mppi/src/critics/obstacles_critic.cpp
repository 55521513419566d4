#include "mrpb/mppi/critics/obstacles_critic.hpp"

namespace mrpb::mppi {

void ObstaclesCritic::score(CriticData& data) const {
  const Rollouts& r = data.rollouts;
  const bool near_goal = data.path.length < p_.obstacles_near_goal_distance;
  const float radius = static_cast<float>(data.map.inflation().inscribed_radius);
  const float inflation = static_cast<float>(data.map.inflation().inflation_radius);
  const float margin = static_cast<float>(p_.obstacles_collision_margin_distance);
  Eigen::ArrayXf critical(r.batch()), repulsion(r.batch());
  bool all_collide = true;
  for (int k = 0; k < r.batch(); ++k) {
    float raw = 0.0f, repel = 0.0f;
    bool collides = false;
    for (int j = 0; j < r.steps() && !collides; ++j) {
      const int cell = data.map.index(r.x(k, j), r.y(k, j));
      if (cell < 0) continue;  // off the map is unknown space: no information, no cost
      const float clearance = data.map.distance(cell) - radius;
      if (clearance >= inflation - radius) continue;
      collides = clearance <= 0.0f;
      if (clearance < margin) raw += margin - clearance;
      if (!near_goal) repel += inflation - clearance;
    }
    all_collide = all_collide && collides;
    critical[k] = collides ? static_cast<float>(p_.obstacles_collision_cost) : raw;
    repulsion[k] = repel;
  }
  // Repulsion relative to the batch's best and per step, a preference rather than a penalty.
  data.costs += static_cast<float>(p_.obstacles_critical_weight) * critical +
                static_cast<float>(p_.obstacles_repulsion_weight) *
                    (repulsion - repulsion.minCoeff()) / static_cast<float>(r.steps());
  data.fail = data.fail || all_collide;
}

}  // namespace mrpb::mppi
