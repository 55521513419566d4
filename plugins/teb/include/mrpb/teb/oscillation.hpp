// teb_local_planner's oscillation recovery (FailureDetector in recovery_behaviors.cpp, its use in
// TebLocalPlannerROS::configureBackupModes). The commands of the last oscillation_filter_duration
// seconds, normalised by the velocity limits, count as oscillating when both means are small
// (|v| < v_eps, |omega| < omega_eps) while omega changes sign more than once. Then the robot's
// current turning direction is preferred (PreferRotationEdge on the first segments) until
// oscillation_recovery_min_duration seconds have passed without another detection.
#pragma once

#include <deque>
#include <optional>

#include "mrpb/teb/config.hpp"

namespace mrpb::teb {

class OscillationRecovery {
 public:
  // The turning direction to prefer in the call at `time` (s): +1 left, -1 right, 0 none.
  // `measured_omega` (rad/s) picks the direction when a recovery starts.
  int preferredTurn(const TebConfig& cfg, double time, double measured_omega);
  // Records the command the call at `time` sent (body frame).
  void record(const TebConfig& cfg, double time, double v, double omega);
  void reset();

 private:
  struct Sample {
    double time, v, omega;  // v and omega normalised by their limits
  };
  bool oscillating(const TebConfig& cfg, double time) const;

  std::deque<Sample> window_;
  std::optional<double> last_detection_;  // s
  int preferred_ = 0;
};

}  // namespace mrpb::teb
