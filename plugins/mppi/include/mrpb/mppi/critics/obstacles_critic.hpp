// Obstacles: clearance along every rollout point, from the exact distance to the nearest
// lethal cell. A point within the robot's radius is a collision; closer than the collision
// margin it costs the shortfall; within the inflation radius it is repelled.
#pragma once

#include <array>

#include "mrpb/mppi/critic.hpp"
#include "mrpb/planner.hpp"

namespace mrpb::mppi {

struct ObstaclesCriticParams {
  double obstacles_repulsion_weight = 1.5;
  double obstacles_critical_weight = 20.0;
  double obstacles_collision_cost = 1e5;
  double obstacles_collision_margin_distance = 0.1;
  double obstacles_near_goal_distance = 0.5;
};

class ObstaclesCritic : public Critic {
 public:
  explicit ObstaclesCritic(const ObstaclesCriticParams& p) : p_(p) {}
  void score(CriticData& data) const override;

  template <class P>
  static auto schema() {
    using S = mrpb::ParamSchema<P>;
    using O = ObstaclesCriticParams;
    return std::array{
        S::real("obstacles.repulsion_weight", &O::obstacles_repulsion_weight, 0.0, 1e4, "1/m",
                "Weight of the repulsion within the inflation radius."),
        S::real("obstacles.critical_weight", &O::obstacles_critical_weight, 0.0, 1e4, "1/m",
                "Weight of collisions and of clearance below the collision margin."),
        S::real("obstacles.collision_cost", &O::obstacles_collision_cost, 0.0, 1e9, "m",
                "Raw cost of a rollout that touches an obstacle."),
        S::real("obstacles.collision_margin_distance", &O::obstacles_collision_margin_distance, 0.0,
                5.0, "m", "Clearance below which a point is punished for the shortfall."),
        S::real("obstacles.near_goal_distance", &O::obstacles_near_goal_distance, 0.0, 10.0, "m",
                "Below this remaining path length there is no repulsion.")};
  }

 private:
  ObstaclesCriticParams p_;
};

}  // namespace mrpb::mppi
