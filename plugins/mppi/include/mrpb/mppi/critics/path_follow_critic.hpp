// PathFollow: pulls the rollouts' ends forward along the path, to a point a few indices past
// the furthest one reached (past any blocked points), while the goal is still far.
#pragma once

#include <array>

#include "mrpb/mppi/critic.hpp"
#include "mrpb/planner.hpp"

namespace mrpb::mppi {

struct PathFollowCriticParams {
  double path_follow_weight = 5.0;
  int path_follow_offset_from_furthest = 6;
  double path_follow_threshold_to_consider = 1.4;
};

class PathFollowCritic : public Critic {
 public:
  explicit PathFollowCritic(const PathFollowCriticParams& p) : p_(p) {}
  void score(CriticData& data) const override;

  template <class P>
  static auto schema() {
    using S = mrpb::ParamSchema<P>;
    using F = PathFollowCriticParams;
    return std::array{
        S::real("path_follow.weight", &F::path_follow_weight, 0.0, 1e4, "1/m",
                "Weight of the distance from a rollout's end to the target path point."),
        S::integer("path_follow.offset_from_furthest", &F::path_follow_offset_from_furthest, 0,
                   10000, "", "Path points past the furthest one reached to aim at."),
        S::real("path_follow.threshold_to_consider", &F::path_follow_threshold_to_consider, 0.0,
                100.0, "m", "Remaining path length below which the critic stands aside.")};
  }

 private:
  PathFollowCriticParams p_;
};

}  // namespace mrpb::mppi
