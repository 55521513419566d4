// What DWA does once inside the goal's xy tolerance (base_local_planner
// LatchedStopRotateController): brake to a stop, then turn in place to the goal yaw.
#pragma once

#include <functional>

#include "mrpb/planner.h"

namespace mrpb::dwa {

struct GoalSettings {
  double xy_goal_tolerance = 0.2;   // m
  double yaw_goal_tolerance = 0.1;  // rad
  bool latch_xy_goal_tolerance = true;
  double trans_stopped_vel = 0.1;  // m/s
  double theta_stopped_vel = 0.1;  // rad/s
  double min_vel_theta = 0.4;      // rad/s
  double max_vel_theta = 1.0;      // rad/s
  double acc_lim_x = 2.5;          // m/s^2
  double acc_lim_theta = 3.2;      // rad/s^2
};

class StopRotateController {
 public:
  // Tests a command from the current state; true when its trajectory scores >= 0.
  using CommandCheck = std::function<bool(const mrpb_twist2& command)>;

  // Inside the xy tolerance, or latched there before (when latching is on). Latches.
  bool isPositionReached(const GoalSettings& s, const mrpb_pose2& pose, const mrpb_pose2& goal);
  // Position reached, yaw within tolerance and the robot stopped.
  bool isGoalReached(const GoalSettings& s, const mrpb_pose2& pose, const mrpb_twist2& vel,
                     const mrpb_pose2& goal);
  // The stop-or-rotate command for this period into `cmd`; false (cmd zero) when the command
  // fails `check`. `period` is the controller period, s.
  bool computeCommand(const GoalSettings& s, const mrpb_pose2& pose, const mrpb_twist2& vel,
                      const mrpb_pose2& goal, double period, const CommandCheck& check,
                      mrpb_twist2& cmd);

  // A new plan clears the latch (DWAPlannerROS::setPlan) but not the rotation state.
  void resetLatching() { latched_ = false; }
  void reset() { latched_ = rotating_ = false; }
  bool latched() const { return latched_; }
  bool rotating() const { return rotating_; }

 private:
  bool stopWithAccLimits(const GoalSettings& s, const mrpb_twist2& vel, double period,
                         const CommandCheck& check, mrpb_twist2& cmd) const;
  bool rotateToGoal(const GoalSettings& s, const mrpb_pose2& pose, const mrpb_twist2& vel,
                    const mrpb_pose2& goal, double period, const CommandCheck& check,
                    mrpb_twist2& cmd) const;

  bool latched_ = false;
  bool rotating_ = false;
};

// angles::shortest_angular_distance: to - from wrapped into [-pi, pi].
double shortestAngularDistance(double from, double to);

}  // namespace mrpb::dwa
