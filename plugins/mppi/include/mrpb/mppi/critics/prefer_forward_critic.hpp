// PreferForward: the distance a rollout would drive backwards, away from the goal.
#pragma once

#include <array>

#include "mrpb/mppi/critic.hpp"
#include "mrpb/planner.hpp"

namespace mrpb::mppi {

struct PreferForwardCriticParams {
  double prefer_forward_weight = 5.0;
  double prefer_forward_threshold_to_consider = 0.5;
};

class PreferForwardCritic : public Critic {
 public:
  explicit PreferForwardCritic(const PreferForwardCriticParams& p) : p_(p) {}
  void score(CriticData& data) const override;

  template <class P>
  static auto schema() {
    using S = mrpb::ParamSchema<P>;
    using F = PreferForwardCriticParams;
    return std::array{
        S::real("prefer_forward.weight", &F::prefer_forward_weight, 0.0, 1e4, "1/m",
                "Weight of the distance driven backwards."),
        S::real("prefer_forward.threshold_to_consider", &F::prefer_forward_threshold_to_consider,
                0.0, 100.0, "m", "Remaining path length below which the critic stands aside.")};
  }

 private:
  PreferForwardCriticParams p_;
};

}  // namespace mrpb::mppi
