#include "mrpb/mppi/critics/twirling_critic.hpp"

namespace mrpb::mppi {

void TwirlingCritic::score(CriticData& data) const {
  if (data.path.length < p_.twirling_threshold_to_consider) return;
  data.costs += static_cast<float>(p_.twirling_weight) * data.rollouts.wz.abs().rowwise().mean();
}

}  // namespace mrpb::mppi
