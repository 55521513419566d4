// PathAlign: how far a rollout strays from the path, as the mean distance of every few points
// to the path point at the same arc length. It stands aside near the goal, while the rollouts
// reach only the path's first points, and where obstacles block much of the path (let the
// collision critics lead there).
#pragma once

#include <array>

#include "mrpb/mppi/critic.hpp"
#include "mrpb/planner.hpp"

namespace mrpb::mppi {

struct PathAlignCriticParams {
  double path_align_weight = 10.0;
  double path_align_max_path_occupancy_ratio = 0.07;
  int path_align_offset_from_furthest = 20;
  int path_align_point_step = 4;
  double path_align_threshold_to_consider = 0.5;
};

class PathAlignCritic : public Critic {
 public:
  explicit PathAlignCritic(const PathAlignCriticParams& p) : p_(p) {}
  void score(CriticData& data) const override;

  template <class P>
  static auto schema() {
    using S = mrpb::ParamSchema<P>;
    using A = PathAlignCriticParams;
    return std::array{
        S::real("path_align.weight", &A::path_align_weight, 0.0, 1e4, "1/m",
                "Weight of the mean distance to the path at equal arc length."),
        S::real("path_align.max_path_occupancy_ratio", &A::path_align_max_path_occupancy_ratio, 0.0,
                1.0, "", "Share of blocked path points above which the critic stands aside."),
        S::integer("path_align.offset_from_furthest", &A::path_align_offset_from_furthest, 0, 10000,
                   "", "Path points the rollouts must reach before the critic applies."),
        S::integer("path_align.point_step", &A::path_align_point_step, 1, 100, "",
                   "Every how many rollout points the distance is taken."),
        S::real("path_align.threshold_to_consider", &A::path_align_threshold_to_consider, 0.0,
                100.0, "m", "Remaining path length below which the critic stands aside.")};
  }

 private:
  PathAlignCriticParams p_;
};

}  // namespace mrpb::mppi
