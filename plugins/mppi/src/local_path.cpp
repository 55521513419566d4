#include "mrpb/mppi/local_path.hpp"

#include <cmath>
#include <vector>

namespace mrpb::mppi {

namespace {

// The index of the plan's pose nearest `pose` among those within `window` metres of arc
// length from the start (the host's plan already starts near the robot).
std::uint32_t nearestIndex(const mrpb_path_view& plan, const mrpb_pose2& pose, double window) {
  std::uint32_t best = 0;
  double best_d2 = INFINITY, arc = 0.0;
  for (std::uint32_t i = 0; i < plan.count && arc <= window; ++i) {
    if (i > 0)
      arc +=
          std::hypot(plan.poses[i].x - plan.poses[i - 1].x, plan.poses[i].y - plan.poses[i - 1].y);
    const double d2 = std::pow(plan.poses[i].x - pose.x, 2) + std::pow(plan.poses[i].y - pose.y, 2);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}

}  // namespace

LocalPath makeLocalPath(const mrpb_path_view& plan, const mrpb_pose2& pose, double step,
                        double prune_distance) {
  LocalPath path;
  if (plan.count == 0) return path;
  std::vector<float> xs, ys;
  std::uint32_t i = nearestIndex(plan, pose, prune_distance);
  xs.push_back(static_cast<float>(plan.poses[i].x));
  ys.push_back(static_cast<float>(plan.poses[i].y));
  // Walk the plan's segments, placing a point every `step` metres of arc length.
  double travelled = 0.0, next = step;
  for (; i + 1 < plan.count && travelled < prune_distance; ++i) {
    const mrpb_pose2 &a = plan.poses[i], &b = plan.poses[i + 1];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    while (next <= travelled + len && next <= prune_distance) {
      const double t = (next - travelled) / len;
      xs.push_back(static_cast<float>(a.x + t * (b.x - a.x)));
      ys.push_back(static_cast<float>(a.y + t * (b.y - a.y)));
      next += step;
    }
    travelled += len;
  }
  // The plan's end is kept exactly when it lies within the pruned length: it is the goal.
  const mrpb_pose2& last = plan.poses[i];
  if (travelled <= prune_distance &&
      (xs.back() != static_cast<float>(last.x) || ys.back() != static_cast<float>(last.y))) {
    xs.push_back(static_cast<float>(last.x));
    ys.push_back(static_cast<float>(last.y));
  }
  const int n = static_cast<int>(xs.size());
  path.x = Eigen::Map<const Eigen::ArrayXf>(xs.data(), n);
  path.y = Eigen::Map<const Eigen::ArrayXf>(ys.data(), n);
  path.arc = Eigen::ArrayXf::Zero(n);
  for (int k = 1; k < n; ++k)
    path.arc[k] =
        path.arc[k - 1] + std::hypot(path.x[k] - path.x[k - 1], path.y[k] - path.y[k - 1]);
  path.length = path.arc[n - 1];
  return path;
}

}  // namespace mrpb::mppi
