#include "mrpb/teb/command.hpp"

#include <algorithm>
#include <cmath>

namespace mrpb::teb {

std::optional<Twist2> extractCommand(const Band& band, const TebConfig& cfg) {
  if (band.size() < 2) return std::nullopt;
  int k = std::max(1, std::min(cfg.control_look_ahead_poses,
                               band.size() - 1 - cfg.prevent_look_ahead_poses_near_goal));
  double t = 0.0;
  for (int c = 0; c < k; ++c) {
    t += band.dts[c];
    if (t >= cfg.dt_ref * k) {
      k = c + 1;
      break;
    }
  }
  if (t <= 0.0) return std::nullopt;
  const Pose2& a = band.poses[0];
  const Pose2& b = band.poses[k];
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double forward = dx * std::cos(a.theta) + dy * std::sin(a.theta);
  const double sign = forward < 0.0 ? -1.0 : 1.0;  // TEB's sign(0) is +1 here
  return Twist2{sign * std::hypot(dx, dy) / t, normalizeAngle(b.theta - a.theta) / t};
}

Twist2 saturate(Twist2 cmd, const SaturationLimits& lim) {
  double ratio_v = 1.0, ratio_w = 1.0;
  if (cmd.v > lim.max_vel_x) ratio_v = lim.max_vel_x / cmd.v;
  if (cmd.v < -lim.max_vel_x_backwards) {
    // TEB leaves v unclamped when reversing is disallowed; a robot without reverse gets 0.
    ratio_v = lim.max_vel_x_backwards > 0.0 ? -lim.max_vel_x_backwards / cmd.v : 0.0;
  }
  if (cmd.omega > lim.max_vel_theta) ratio_w = lim.max_vel_theta / cmd.omega;
  if (cmd.omega < -lim.max_vel_theta) ratio_w = -lim.max_vel_theta / cmd.omega;
  if (lim.proportional) ratio_v = ratio_w = std::min(ratio_v, ratio_w);
  cmd.v *= ratio_v;
  cmd.omega *= ratio_w;
  if (std::abs(cmd.v) > lim.max_vel_trans) cmd.v *= lim.max_vel_trans / std::abs(cmd.v);
  return cmd;
}

}  // namespace mrpb::teb
