#include "mrpb/ompl_local/unicycle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mrpb::ompl_local {

VelocityLimits VelocityLimits::of(const mrpb_robot& robot) {
  return {robot.min_vx, robot.max_vx, robot.max_omega, robot.acc_vx, robot.acc_omega};
}

double normalizeAngle(double a) {
  const double r = std::remainder(a, 2.0 * std::numbers::pi);
  return r >= std::numbers::pi ? r - 2.0 * std::numbers::pi : r;
}

mrpb_pose2 advanceArc(const mrpb_pose2& p, double v, double omega, double dt) {
  const double dtheta = omega * dt;
  // Below this turn the arc formula loses precision; the chord of a tiny turn is the
  // mid-heading segment to second order.
  if (std::abs(dtheta) < 1e-9) {
    const double mid = p.theta + 0.5 * dtheta;
    return {p.x + v * dt * std::cos(mid), p.y + v * dt * std::sin(mid), p.theta + dtheta};
  }
  const double r = v / omega;
  const double theta = p.theta + dtheta;
  return {p.x + r * (std::sin(theta) - std::sin(p.theta)),
          p.y - r * (std::cos(theta) - std::cos(p.theta)), theta};
}

double approach(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}

UnicycleState propagate(const UnicycleState& start, double v_cmd, double omega_cmd, double duration,
                        int substeps, const VelocityLimits& limits) {
  const double h = duration / std::max(1, substeps);
  const double v_target = std::clamp(v_cmd, limits.min_v, limits.max_v);
  const double w_target = std::clamp(omega_cmd, -limits.max_omega, limits.max_omega);
  UnicycleState s = start;
  for (int i = 0; i < std::max(1, substeps); ++i) {
    s.v = approach(s.v, v_target, limits.acc_v * h);
    s.omega = approach(s.omega, w_target, limits.acc_omega * h);
    const mrpb_pose2 p = advanceArc({s.x, s.y, s.theta}, s.v, s.omega, h);
    s.x = p.x;
    s.y = p.y;
    s.theta = normalizeAngle(p.theta);
  }
  return s;
}

}  // namespace mrpb::ompl_local
