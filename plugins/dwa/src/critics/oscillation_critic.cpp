#include "mrpb/dwa/critics/oscillation_critic.hpp"

#include <cmath>

namespace mrpb::dwa {

double OscillationCritic::score(const Trajectory& traj) const {
  const mrpb_twist2& v = traj.velocity;
  const bool forbidden = (only_.forward_pos && v.vx < 0.0) || (only_.forward_neg && v.vx > 0.0) ||
                         (only_.strafe_pos && v.vy < 0.0) || (only_.strafe_neg && v.vy > 0.0) ||
                         (only_.rot_pos && v.omega < 0.0) || (only_.rot_neg && v.omega > 0.0);
  return forbidden ? kRejected : 0.0;
}

bool OscillationCritic::track(double v, bool& pos, bool& neg, bool& pos_only, bool& neg_only) {
  bool latched = false;
  if (v < 0.0) {
    if (pos) neg_only = latched = true;
    pos = false;
    neg = true;
  }
  if (v > 0.0) {
    if (neg) pos_only = latched = true;
    neg = false;
    pos = true;
  }
  return latched;
}

bool OscillationCritic::setFlags(const Trajectory& chosen, double min_vel_trans) {
  const mrpb_twist2& v = chosen.velocity;
  bool latched = track(v.vx, forward_pos_, forward_neg_, only_.forward_pos, only_.forward_neg);
  // Strafing and rotation flips only count while the robot barely translates.
  if (std::fabs(v.vx) <= min_vel_trans) {
    latched |= track(v.vy, strafe_pos_, strafe_neg_, only_.strafe_pos, only_.strafe_neg);
    latched |= track(v.omega, rot_pos_, rot_neg_, only_.rot_pos, only_.rot_neg);
  }
  return latched;
}

void OscillationCritic::updateFlags(const mrpb_pose2& pose, const Trajectory& chosen,
                                    double min_vel_trans) {
  if (chosen.cost < 0.0) return;
  if (setFlags(chosen, min_vel_trans)) prev_stationary_ = pose;
  const bool any = only_.forward_pos || only_.forward_neg || only_.strafe_pos || only_.strafe_neg ||
                   only_.rot_pos || only_.rot_neg;
  if (!any) return;
  const double dx = pose.x - prev_stationary_.x, dy = pose.y - prev_stationary_.y;
  if (dx * dx + dy * dy > reset_dist_ * reset_dist_ ||
      std::fabs(pose.theta - prev_stationary_.theta) > reset_angle_) {
    resetFlags();
  }
}

void OscillationCritic::resetFlags() {
  only_ = {};
  forward_pos_ = forward_neg_ = strafe_pos_ = strafe_neg_ = rot_pos_ = rot_neg_ = false;
}

}  // namespace mrpb::dwa
