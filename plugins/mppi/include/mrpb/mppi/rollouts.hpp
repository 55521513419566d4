// The batch MPPI samples and the sequence it optimises. Arrays are batch x time steps,
// column-major, so that one column (one time step of every rollout) is contiguous and the
// time recursions vectorise over the batch.
#pragma once

#include <Eigen/Core>

namespace mrpb::mppi {

using Batch = Eigen::ArrayXXf;

struct Rollouts {
  Batch cvx, cwz;                  // the sampled controls: the sequence plus noise
  Batch vx, wz;                    // what the motion model makes of them
  Batch x, y, yaw;                 // the pose after each step
  Batch heading_cos, heading_sin;  // scratch of the integration, kept to reuse its storage

  void resize(int batch, int steps) {
    for (Batch* a : {&cvx, &cwz, &vx, &wz, &x, &y, &yaw}) a->resize(batch, steps);
  }
  int batch() const { return static_cast<int>(x.rows()); }
  int steps() const { return static_cast<int>(x.cols()); }
};

// The optimised controls, one per time step.
struct ControlSequence {
  Eigen::ArrayXf vx, wz;

  void reset(int steps) {
    vx = Eigen::ArrayXf::Zero(steps);
    wz = Eigen::ArrayXf::Zero(steps);
  }
};

// The robot's limits as the optimiser uses them (from mrpb_robot).
struct Limits {
  float min_vx, max_vx, max_wz;  // m/s, m/s, rad/s
  float acc_vx, acc_wz;          // m/s^2, rad/s^2 (symmetric, as the ABI states them)
};

}  // namespace mrpb::mppi
