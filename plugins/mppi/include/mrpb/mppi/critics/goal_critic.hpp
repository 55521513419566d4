// Goal: once the remaining path is short, the mean distance of a rollout's points to the goal.
#pragma once

#include <array>

#include "mrpb/mppi/critic.hpp"
#include "mrpb/planner.hpp"

namespace mrpb::mppi {

struct GoalCriticParams {
  double goal_weight = 15.0;
  double goal_threshold_to_consider = 1.4;
};

class GoalCritic : public Critic {
 public:
  explicit GoalCritic(const GoalCriticParams& p) : p_(p) {}
  void score(CriticData& data) const override;

  template <class P>
  static auto schema() {
    using S = mrpb::ParamSchema<P>;
    return std::array{
        S::real("goal.weight", &GoalCriticParams::goal_weight, 0.0, 1e4, "1/m",
                "Weight of the mean distance to the goal."),
        S::real("goal.threshold_to_consider", &GoalCriticParams::goal_threshold_to_consider, 0.0,
                100.0, "m", "Remaining path length below which the critic applies.")};
  }

 private:
  GoalCriticParams p_;
};

}  // namespace mrpb::mppi
