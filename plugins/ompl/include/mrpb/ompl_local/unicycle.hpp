// The differential-drive (unicycle) model the control planner propagates: velocities follow a
// commanded velocity within acceleration limits, as the simulated robot does, and the pose
// moves along exact circular arcs.
#pragma once

#include "mrpb/planner.h"

namespace mrpb::ompl_local {

struct VelocityLimits {
  double min_v = -0.2;     // m/s
  double max_v = 0.55;     // m/s
  double max_omega = 1.0;  // rad/s, symmetric
  double acc_v = 2.5;      // m/s^2
  double acc_omega = 3.2;  // rad/s^2

  static VelocityLimits of(const mrpb_robot& robot);
};

struct UnicycleState {
  double x = 0.0, y = 0.0, theta = 0.0;  // m, m, rad (map frame)
  double v = 0.0, omega = 0.0;           // m/s, rad/s (body frame)
};

// The pose after moving for dt at constant (v, omega): an arc, or a segment when omega = 0.
mrpb_pose2 advanceArc(const mrpb_pose2& pose, double v, double omega, double dt);

// Moves `current` toward `target` by at most `max_step`.
double approach(double current, double target, double max_step);

// Integrates the model over `duration` s in `substeps` equal steps. In each step the velocity
// first moves toward the (limit-clamped) command by at most acc * step, then the pose follows
// the arc of that velocity.
UnicycleState propagate(const UnicycleState& start, double v_cmd, double omega_cmd, double duration,
                        int substeps, const VelocityLimits& limits);

// The angle in [-pi, pi), OMPL's SO2 range: OMPL rejects a yaw of exactly pi as out of bounds.
double normalizeAngle(double a);

}  // namespace mrpb::ompl_local
