// Hand-made rollouts and the critic inputs around them, for the MPPI tests.
#pragma once

#include <initializer_list>
#include <vector>

#include "mrpb/mppi/critic_data.hpp"
#include "mrpb/mppi/local_map.hpp"
#include "mrpb/mppi/local_path.hpp"
#include "mrpb/mppi/rollouts.hpp"
#include "planner_scene.hpp"

namespace mrpb::mppi::testing {

inline constexpr float kDt = 0.05f;
inline const Limits kLimits{-0.2f, 0.55f, 1.0f, 2.5f, 3.2f};  // the MRPB robot

// `batch` rollouts of `steps` steps, all at rest at the origin facing +x.
inline Rollouts restingRollouts(int batch, int steps) {
  Rollouts r;
  r.resize(batch, steps);
  for (Batch* a : {&r.cvx, &r.cwz, &r.vx, &r.wz, &r.x, &r.y, &r.yaw}) a->setZero();
  return r;
}

// Rollout k's points run evenly along y = y0 from x0 to x1.
inline void straightRollout(Rollouts& r, int k, float x0, float x1, float y0) {
  const int n = r.steps();
  for (int j = 0; j < n; ++j) {
    r.x(k, j) = x0 + (x1 - x0) * static_cast<float>(j) / static_cast<float>(n - 1);
    r.y(k, j) = y0;
    r.yaw(k, j) = x1 >= x0 ? 0.0f : 3.14159265f;
    r.vx(k, j) = r.cvx(k, j) = (x1 - x0) / ((n - 1) * kDt);
  }
}

// A free 8 x 8 m map at 0.1 m, its corner at (-4, -4), inflated for the MRPB robot.
struct Scene {
  mrpb::testing::TestMap cells{80, 80, 0.1, -4.0, -4.0};
  LocalMap map;
  LocalPath path;
  Eigen::ArrayXf costs;

  void inflate(double inflation_radius = 0.55, double scaling = 10.0) {
    map.update(cells.view(), {0.17, inflation_radius, scaling});
  }
  // A straight plan from (x0, 0) to (x1, 0), resampled as the planner does.
  void straightPath(double x0, double x1, double prune = 100.0) {
    const std::vector<mrpb_pose2> plan = mrpb::testing::straightPlan(x0, 0.0, x1, 0.0, 0.1);
    const mrpb_path_view view{sizeof(mrpb_path_view), static_cast<std::uint32_t>(plan.size()),
                              plan.data()};
    path = makeLocalPath(view, {x0, 0.0, 0.0}, 0.05, prune);
  }
  CriticData data(const Rollouts& r, const mrpb_pose2& pose = {0.0, 0.0, 0.0},
                  const mrpb_pose2& goal = {10.0, 0.0, 0.0}) {
    costs = Eigen::ArrayXf::Zero(r.batch());
    return CriticData(r, path, map, pose, goal, kLimits, kDt, costs);
  }
};

}  // namespace mrpb::mppi::testing
