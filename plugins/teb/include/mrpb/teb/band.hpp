// The timed elastic band: poses s_0..s_{n-1} and the time intervals dt_0..dt_{n-2} between them.
// s_0 (the robot) and s_{n-1} (the local goal) stay fixed during optimisation.
#pragma once

#include <span>
#include <vector>

#include "mrpb/geometry.hpp"

namespace mrpb::teb {

struct Band {
  std::vector<Pose2> poses;
  std::vector<double> dts;  // dts[i] is the time from poses[i] to poses[i+1], s

  int size() const { return static_cast<int>(poses.size()); }
  bool empty() const { return poses.empty(); }
  void clear() {
    poses.clear();
    dts.clear();
  }
  double duration() const;
};

// The pose halfway between a and b, with the circular mean of their yaws.
Pose2 averagePose(const Pose2& a, const Pose2& b);

// TEB's estimateDeltaT: the time to go from a to b at the velocity limits (at least dt_min).
double estimateDeltaT(const Pose2& a, const Pose2& b, double max_vel_x, double max_vel_theta,
                      double dt_min);

struct BandInitDef {
  double max_vel_x = 0.55;     // m/s
  double max_vel_theta = 0.3;  // rad/s
  bool overwrite_orientation = true;
  bool allow_backwards = false;
  int min_samples = 3;
  double dt_min = 1e-3;  // s
};

// TEB's initTrajectoryToGoal(plan): plan.front() is the start, plan.back() the goal (with its
// yaw); intermediate yaws are bearings to the next point when overwrite_orientation is set.
// Needs at least two plan poses.
Band initBandFromPlan(std::span<const Pose2> plan, const BandInitDef& def);

// TEB's updateAndPruneTEB: drops the poses the robot has passed (looking at most
// min(n - min_samples, 10) poses ahead), then overwrites the start and the goal.
void updateAndPruneBand(Band& band, const Pose2& start, const Pose2& goal, int min_samples);

// TEB's autoResize: splits intervals longer than dt_ref + dt_hysteresis (while there are fewer
// than max_samples intervals) and merges those shorter than dt_ref - dt_hysteresis (while there
// are more than min_samples). One sweep when fast_mode, else up to 100 until nothing changes.
void autoResize(Band& band, double dt_ref, double dt_hysteresis, int min_samples, int max_samples,
                bool fast_mode);

}  // namespace mrpb::teb
