// The dynamic window and its velocity samples (base_local_planner SimpleTrajectoryGenerator with
// use_dwa = true, and VelocityIterator).
#pragma once

#include <vector>

#include "mrpb/planner.h"

namespace mrpb::dwa {

// A closed velocity interval; min > max is possible (then samples run downwards, as in ROS).
struct Range {
  double min;
  double max;
};

struct VelocityWindow {
  Range x;      // m/s
  Range y;      // m/s, always [0, 0]: differential drive
  Range theta;  // rad/s
};

struct WindowLimits {
  double min_vel_x, max_vel_x;  // m/s
  double max_vel_theta;         // rad/s, symmetric
  double acc_lim_x;             // m/s^2
  double acc_lim_theta;         // rad/s^2
};

// The velocities reachable from `vel` (body frame) within one controller `period` (s).
VelocityWindow dynamicWindow(const mrpb_twist2& vel, const WindowLimits& limits, double period);

// Evenly spaced values over `r`, both ends included, max(2, n) of them, plus 0 inserted where
// the sequence crosses it; a collapsed range gives its single value. Appends to `out`.
void sampleRange(const Range& r, int n, std::vector<double>& out);

// Every (vx, vy, omega) combination: vx outer, then vy, then omega, each in sampleRange order.
void sampleWindow(const VelocityWindow& w, int vx_samples, int vth_samples,
                  std::vector<mrpb_twist2>& out);

}  // namespace mrpb::dwa
