// The differential-drive motion model: velocities reachable from the previous step under the
// robot's acceleration limits, turn rates within its limit, then poses by Euler integration.
// Forward speed beyond its limits is left to the Constraint critic, as in Nav2: a rollout that
// would drive faster than the robot can is charged for it, not made identical to one at the
// limit (which would charge nothing, or, charging the samples, hold the mean well below it).
#pragma once

#include "mrpb/mppi/rollouts.hpp"
#include "mrpb/planner.h"

namespace mrpb::mppi {

// Fills r.vx, r.wz from the sampled controls r.cvx, r.cwz, starting from the measured
// velocity (v0, w0): step j's velocity is its control clamped to what the accelerations allow
// from step j-1's (step -1 being the measured one), and the turn rate to +-max_wz.
void predictVelocities(Rollouts& r, float v0, float w0, const Limits& limits, float dt);

// Fills r.x, r.y, r.yaw: yaw_j = yaw0 + dt * sum_{i<=j} wz_i and
// x_j = x0 + dt * sum_{i<=j} vx_i cos(yaw_{i-1}) with yaw_{-1} = yaw0 (y likewise).
void integratePoses(Rollouts& r, const mrpb_pose2& start, float dt);

}  // namespace mrpb::mppi
