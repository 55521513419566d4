// Forbids reversing the direction of travel or rotation until the robot has moved a little
// (base_local_planner OscillationCostFunction). Scale 1.
#pragma once

#include "mrpb/dwa/critics/trajectory_critic.hpp"

namespace mrpb::dwa {

class OscillationCritic : public TrajectoryCritic {
 public:
  static constexpr double kRejected = -5.0;

  void setResetThresholds(double reset_dist, double reset_angle) {
    reset_dist_ = reset_dist;
    reset_angle_ = reset_angle;
  }
  // -5 when a latched "only" flag forbids the sign of the trajectory's velocity, else 0.
  double score(const Trajectory& traj) const override;
  // After each cycle with the chosen trajectory (ignored when its cost is negative): latches
  // flags on sign flips, then clears them once the robot is far enough from where one was set.
  void updateFlags(const mrpb_pose2& pose, const Trajectory& chosen, double min_vel_trans);
  void resetFlags();

  // Which signs are still allowed (true = only that sign), for inspection.
  struct OnlyFlags {
    bool forward_pos, forward_neg, strafe_pos, strafe_neg, rot_pos, rot_neg;
  };
  OnlyFlags only() const { return only_; }

 private:
  // One axis: remembers the last sign and latches "only" when it flips. Returns true if it latched.
  static bool track(double v, bool& pos, bool& neg, bool& pos_only, bool& neg_only);
  bool setFlags(const Trajectory& chosen, double min_vel_trans);

  double reset_dist_ = 0.05, reset_angle_ = 0.2;
  OnlyFlags only_{};
  bool forward_pos_ = false, forward_neg_ = false, strafe_pos_ = false, strafe_neg_ = false;
  bool rot_pos_ = false, rot_neg_ = false;
  mrpb_pose2 prev_stationary_{0.0, 0.0, 0.0};
};

}  // namespace mrpb::dwa
