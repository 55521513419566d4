#include "mrpb/dwa/trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace mrpb::dwa {
namespace {

constexpr double kEps = 1e-4;

bool admissible(const mrpb_twist2& v, const RolloutSettings& s) {
  const double vmag = std::hypot(v.vx, v.vy);
  const bool too_slow = (s.min_vel_trans >= 0.0 && vmag + kEps < s.min_vel_trans) &&
                        (s.min_vel_theta >= 0.0 && std::fabs(v.omega) + kEps < s.min_vel_theta);
  const bool too_fast = s.max_vel_trans >= 0.0 && vmag - kEps > s.max_vel_trans;
  return !too_slow && !too_fast;
}

}  // namespace

void Trajectory::addPose(const mrpb_pose2& p) { addPose(p, std::cos(p.theta), std::sin(p.theta)); }

bool rollout(const mrpb_pose2& start, const mrpb_twist2& sample, const RolloutSettings& settings,
             Trajectory& traj) {
  traj.velocity = sample;
  traj.cost = -1.0;
  traj.clearPoses();
  if (!admissible(sample, settings)) return false;
  const double vmag = std::hypot(sample.vx, sample.vy);
  const int steps = static_cast<int>(std::ceil(
      std::max(vmag * settings.sim_time / settings.sim_granularity,
               std::fabs(sample.omega) * settings.sim_time / settings.angular_sim_granularity)));
  if (steps == 0) return false;
  const double dt = settings.sim_time / steps;
  traj.time_delta = dt;
  mrpb_pose2 p = start;
  for (int i = 0; i < steps; ++i) {
    const double c = std::cos(p.theta), s = std::sin(p.theta);
    traj.addPose(p, c, s);
    p.x += (sample.vx * c - sample.vy * s) * dt;
    p.y += (sample.vx * s + sample.vy * c) * dt;
    p.theta += sample.omega * dt;
  }
  return true;
}

}  // namespace mrpb::dwa
