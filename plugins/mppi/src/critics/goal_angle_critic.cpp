#include "mrpb/mppi/critics/goal_angle_critic.hpp"

#include "mrpb/mppi/angles.hpp"

namespace mrpb::mppi {

void GoalAngleCritic::score(CriticData& data) const {
  if (data.path.length > p_.goal_angle_threshold_to_consider) return;
  const float goal_yaw = static_cast<float>(data.goal.theta);
  data.costs += static_cast<float>(p_.goal_angle_weight) *
                wrapAngle(data.rollouts.yaw - goal_yaw).abs().rowwise().mean();
}

}  // namespace mrpb::mppi
