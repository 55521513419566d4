#include "mrpb/mppi/critics/prefer_forward_critic.hpp"

namespace mrpb::mppi {

void PreferForwardCritic::score(CriticData& data) const {
  if (data.path.length < p_.prefer_forward_threshold_to_consider) return;
  data.costs += static_cast<float>(p_.prefer_forward_weight) * data.dt *
                (-data.rollouts.vx).max(0.0f).rowwise().sum();
}

}  // namespace mrpb::mppi
