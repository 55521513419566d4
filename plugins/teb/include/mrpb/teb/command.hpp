// The velocity command from an optimised band (TEB's getVelocityCommand, extractVelocity and
// saturateVelocity for a differential-drive robot).
#pragma once

#include <optional>

#include "mrpb/teb/band.hpp"
#include "mrpb/teb/config.hpp"

namespace mrpb::teb {

// v = sign(ds . h_0) |p_k - p_0| / T and omega = norm(theta_k - theta_0) / T over the first k
// intervals (control_look_ahead_poses, shortened once T >= dt_ref k); nothing when T <= 0.
std::optional<Twist2> extractCommand(const Band& band, const TebConfig& cfg);

struct SaturationLimits {
  double max_vel_x = 0.55;           // m/s
  double max_vel_x_backwards = 0.2;  // m/s, 0 forbids reversing
  double max_vel_theta = 0.3;        // rad/s
  double max_vel_trans = 0.55;       // m/s
  bool proportional = false;         // scale both by the smaller ratio
};

// Clamps each component by its own ratio (or both by the smaller one), then |v| by
// max_vel_trans.
Twist2 saturate(Twist2 cmd, const SaturationLimits& lim);

}  // namespace mrpb::teb
