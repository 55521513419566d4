#include "mrpb/mppi/critics/goal_critic.hpp"

namespace mrpb::mppi {

void GoalCritic::score(CriticData& data) const {
  if (data.path.length > p_.goal_threshold_to_consider) return;
  const Rollouts& r = data.rollouts;
  const float gx = static_cast<float>(data.goal.x), gy = static_cast<float>(data.goal.y);
  data.costs += static_cast<float>(p_.goal_weight) *
                ((r.x - gx).square() + (r.y - gy).square()).sqrt().rowwise().mean();
}

}  // namespace mrpb::mppi
