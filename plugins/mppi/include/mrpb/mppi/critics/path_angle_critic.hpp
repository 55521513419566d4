// PathAngle: when the path ahead lies far off the robot's heading, the angle between each
// rollout's final heading and the bearing from its end to that path point (forward preference).
#pragma once

#include <array>

#include "mrpb/mppi/critic.hpp"
#include "mrpb/planner.hpp"

namespace mrpb::mppi {

struct PathAngleCriticParams {
  double path_angle_weight = 2.2;
  int path_angle_offset_from_furthest = 4;
  double path_angle_threshold_to_consider = 0.5;
  double path_angle_max_angle_to_furthest = 0.785398;
};

class PathAngleCritic : public Critic {
 public:
  explicit PathAngleCritic(const PathAngleCriticParams& p) : p_(p) {}
  void score(CriticData& data) const override;

  template <class P>
  static auto schema() {
    using S = mrpb::ParamSchema<P>;
    using A = PathAngleCriticParams;
    return std::array{
        S::real("path_angle.weight", &A::path_angle_weight, 0.0, 1e4, "1/rad",
                "Weight of the final heading's error to the path point ahead."),
        S::integer("path_angle.offset_from_furthest", &A::path_angle_offset_from_furthest, 0, 10000,
                   "", "Path points past the furthest one reached to aim at."),
        S::real("path_angle.threshold_to_consider", &A::path_angle_threshold_to_consider, 0.0,
                100.0, "m", "Remaining path length below which the critic stands aside."),
        S::real("path_angle.max_angle_to_furthest", &A::path_angle_max_angle_to_furthest, 0.0,
                3.1416, "rad",
                "Bearing of the path point off the heading above which it applies.")};
  }

 private:
  PathAngleCriticParams p_;
};

}  // namespace mrpb::mppi
