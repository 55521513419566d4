// Twirling: the mean turn rate of a rollout, against needless spinning (off by default, as in
// Nav2's list). It stands aside within the goal tolerance, where turning is the point.
#pragma once

#include <array>

#include "mrpb/mppi/critic.hpp"
#include "mrpb/planner.hpp"

namespace mrpb::mppi {

struct TwirlingCriticParams {
  double twirling_weight = 10.0;
  double twirling_threshold_to_consider = 0.2;
};

class TwirlingCritic : public Critic {
 public:
  explicit TwirlingCritic(const TwirlingCriticParams& p) : p_(p) {}
  void score(CriticData& data) const override;

  template <class P>
  static auto schema() {
    using S = mrpb::ParamSchema<P>;
    using T = TwirlingCriticParams;
    return std::array{
        S::real("twirling.weight", &T::twirling_weight, 0.0, 1e4, "s/rad",
                "Weight of the mean absolute turn rate."),
        S::real("twirling.threshold_to_consider", &T::twirling_threshold_to_consider, 0.0, 100.0,
                "m", "Remaining path length below which the critic stands aside.")};
  }

 private:
  TwirlingCriticParams p_;
};

}  // namespace mrpb::mppi
