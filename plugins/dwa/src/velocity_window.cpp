#include "mrpb/dwa/velocity_window.hpp"

#include <algorithm>

namespace mrpb::dwa {

VelocityWindow dynamicWindow(const mrpb_twist2& vel, const WindowLimits& limits, double period) {
  VelocityWindow w;
  w.x = {std::max(limits.min_vel_x, vel.vx - limits.acc_lim_x * period),
         std::min(limits.max_vel_x, vel.vx + limits.acc_lim_x * period)};
  w.y = {0.0, 0.0};
  w.theta = {std::max(-limits.max_vel_theta, vel.omega - limits.acc_lim_theta * period),
             std::min(limits.max_vel_theta, vel.omega + limits.acc_lim_theta * period)};
  return w;
}

void sampleRange(const Range& r, int n, std::vector<double>& out) {
  if (r.min == r.max) {
    out.push_back(r.min);
    return;
  }
  n = std::max(2, n);
  const double step = (r.max - r.min) / static_cast<double>(n - 1);
  // Accumulating the step, rather than min + j*step, reproduces ROS's samples bit for bit.
  double next = r.min;
  for (int j = 0; j < n - 1; ++j) {
    const double current = next;
    next += step;
    out.push_back(current);
    if (current < 0.0 && next > 0.0) out.push_back(0.0);
  }
  out.push_back(r.max);
}

void sampleWindow(const VelocityWindow& w, int vx_samples, int vth_samples,
                  std::vector<mrpb_twist2>& out) {
  std::vector<double> xs, ys, ths;
  sampleRange(w.x, vx_samples, xs);
  sampleRange(w.y, 1, ys);
  sampleRange(w.theta, vth_samples, ths);
  out.clear();
  out.reserve(xs.size() * ys.size() * ths.size());
  for (double x : xs)
    for (double y : ys)
      for (double th : ths) out.push_back({x, y, th});
}

}  // namespace mrpb::dwa
