// GoalAngle: near the goal, the mean heading error of a rollout's points to the goal's yaw.
#pragma once

#include <array>

#include "mrpb/mppi/critic.hpp"
#include "mrpb/planner.hpp"

namespace mrpb::mppi {

struct GoalAngleCriticParams {
  double goal_angle_weight = 3.0;
  double goal_angle_threshold_to_consider = 0.5;
};

class GoalAngleCritic : public Critic {
 public:
  explicit GoalAngleCritic(const GoalAngleCriticParams& p) : p_(p) {}
  void score(CriticData& data) const override;

  template <class P>
  static auto schema() {
    using S = mrpb::ParamSchema<P>;
    using G = GoalAngleCriticParams;
    return std::array{
        S::real("goal_angle.weight", &G::goal_angle_weight, 0.0, 1e4, "1/rad",
                "Weight of the mean heading error to the goal's yaw."),
        S::real("goal_angle.threshold_to_consider", &G::goal_angle_threshold_to_consider, 0.0,
                100.0, "m", "Remaining path length below which the critic applies.")};
  }

 private:
  GoalAngleCriticParams p_;
};

}  // namespace mrpb::mppi
