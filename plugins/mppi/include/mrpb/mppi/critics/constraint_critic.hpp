// Constraint: a rollout's forward speed beyond the robot's limits, integrated over time (the
// motion model clamps the turn rate itself).
#pragma once

#include <array>

#include "mrpb/mppi/critic.hpp"
#include "mrpb/planner.hpp"

namespace mrpb::mppi {

struct ConstraintCriticParams {
  double constraint_weight = 4.0;
};

class ConstraintCritic : public Critic {
 public:
  explicit ConstraintCritic(const ConstraintCriticParams& p) : p_(p) {}
  void score(CriticData& data) const override;

  template <class P>
  static auto schema() {
    using S = mrpb::ParamSchema<P>;
    return std::array{S::real("constraint.weight", &ConstraintCriticParams::constraint_weight, 0.0,
                              1e4, "s^-1", "Weight of the speed beyond the velocity limits.")};
  }

 private:
  ConstraintCriticParams p_;
};

}  // namespace mrpb::mppi
