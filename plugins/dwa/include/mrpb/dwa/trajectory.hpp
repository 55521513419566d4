// A sampled velocity and its forward simulation (base_local_planner Trajectory and
// SimpleTrajectoryGenerator::generateTrajectory, constant velocity as with use_dwa = true).
#pragma once

#include <vector>

#include "mrpb/planner.h"

namespace mrpb::dwa {

struct Trajectory {
  mrpb_twist2 velocity{0.0, 0.0, 0.0};  // the sample, body frame
  double time_delta = 0.0;              // s between two stored poses
  double cost = -1.0;
  // p0 (the start) .. p_{N-1}; the final integrated pose is not kept. With each pose, the cosine
  // and sine of its yaw, which every critic needs.
  std::vector<mrpb_pose2> poses;
  std::vector<double> cos_theta, sin_theta;

  void clearPoses() {
    poses.clear();
    cos_theta.clear();
    sin_theta.clear();
  }
  void addPose(const mrpb_pose2& p, double c, double s) {
    poses.push_back(p);
    cos_theta.push_back(c);
    sin_theta.push_back(s);
  }
  void addPose(const mrpb_pose2& p);
};

struct RolloutSettings {
  double sim_time = 1.7;                 // s
  double sim_granularity = 0.025;        // m per step at most
  double angular_sim_granularity = 0.1;  // rad per step at most
  double min_vel_trans = 0.1;            // m/s; a negative value disables the check
  double max_vel_trans = 0.55;           // m/s; a negative value disables the check
  double min_vel_theta = 0.4;            // rad/s; a negative value disables the check
};

// Simulates `sample` from `start` into `traj` (its poses are reused, not reallocated). Returns
// false, with no poses, for a sample slower than both minimum speeds, faster than max_vel_trans,
// or one that needs no step at all.
bool rollout(const mrpb_pose2& start, const mrpb_twist2& sample, const RolloutSettings& settings,
             Trajectory& traj);

}  // namespace mrpb::dwa
