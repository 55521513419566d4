// Cost: the inflated local costmap under every second rollout point. A point on a lethal or
// inscribed cell makes the rollout a collision; unknown cells cost critical_cost; elsewhere the
// cell's cost is added, except near the goal, where obstacles are expected to be close.
#pragma once

#include <array>

#include "mrpb/mppi/critic.hpp"
#include "mrpb/planner.hpp"

namespace mrpb::mppi {

struct CostCriticParams {
  double cost_weight = 3.81;
  double cost_critical_cost = 300.0;
  int cost_near_collision_cost = 253;
  double cost_collision_cost = 1e6;
  double cost_near_goal_distance = 0.5;
  int cost_point_step = 2;
};

class CostCritic : public Critic {
 public:
  explicit CostCritic(const CostCriticParams& p) : p_(p) {}
  void score(CriticData& data) const override;

  template <class P>
  static auto schema() {
    using S = mrpb::ParamSchema<P>;
    using C = CostCriticParams;
    return std::array{
        S::real("cost.weight", &C::cost_weight, 0.0, 1e4, "",
                "Weight of the mean cell cost along a rollout (divided by 254)."),
        S::real("cost.critical_cost", &C::cost_critical_cost, 0.0, 1e6, "",
                "Cost of a point on a cell at or above near_collision_cost that is no collision."),
        S::integer("cost.near_collision_cost", &C::cost_near_collision_cost, 1, 255, "",
                   "Cell cost from which a point costs critical_cost."),
        S::real("cost.collision_cost", &C::cost_collision_cost, 0.0, 1e9, "",
                "Cost of a rollout that enters a lethal or inscribed cell."),
        S::real("cost.near_goal_distance", &C::cost_near_goal_distance, 0.0, 10.0, "m",
                "Below this remaining path length only collisions and critical cells count."),
        S::integer("cost.point_step", &C::cost_point_step, 1, 100, "",
                   "Every how many rollout points the map is read.")};
  }

 private:
  CostCriticParams p_;
};

}  // namespace mrpb::mppi
