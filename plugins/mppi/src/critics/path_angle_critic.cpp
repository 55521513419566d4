#include "mrpb/mppi/critics/path_angle_critic.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mrpb/mppi/angles.hpp"

namespace mrpb::mppi {

void PathAngleCritic::score(CriticData& data) const {
  const LocalPath& path = data.path;
  if (path.size() == 0 || path.length < p_.path_angle_threshold_to_consider) return;
  const int target =
      std::min(data.furthestReached() + p_.path_angle_offset_from_furthest, path.size() - 1);
  const float tx = path.x[target], ty = path.y[target];
  const double bearing = std::atan2(ty - data.pose.y, tx - data.pose.x);
  if (std::abs(std::remainder(bearing - data.pose.theta, 2.0 * std::numbers::pi)) <
      p_.path_angle_max_angle_to_furthest)
    return;
  const Rollouts& r = data.rollouts;
  const int end = r.steps() - 1;
  const Eigen::ArrayXf dy = ty - r.y.col(end), dx = tx - r.x.col(end);
  const Eigen::ArrayXf to_target =
      dy.binaryExpr(dx, [](float y, float x) { return std::atan2(y, x); });
  data.costs +=
      static_cast<float>(p_.path_angle_weight) * wrapAngle(to_target - r.yaw.col(end)).abs();
}

}  // namespace mrpb::mppi
