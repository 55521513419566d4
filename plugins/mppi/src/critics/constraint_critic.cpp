#include "mrpb/mppi/critics/constraint_critic.hpp"

namespace mrpb::mppi {

void ConstraintCritic::score(CriticData& data) const {
  const Rollouts& r = data.rollouts;
  const Limits& l = data.limits;
  const auto excess = (r.vx - l.max_vx).max(0.0f) + (l.min_vx - r.vx).max(0.0f);
  data.costs += static_cast<float>(p_.constraint_weight) * data.dt * excess.rowwise().sum();
}

}  // namespace mrpb::mppi
