// Penalises spinning (base_local_planner TwirlingCostFunction): |omega| of the sample.
#pragma once

#include <cmath>

#include "mrpb/dwa/critics/trajectory_critic.hpp"

namespace mrpb::dwa {

class TwirlingCritic : public TrajectoryCritic {
 public:
  double score(const Trajectory& traj) const override { return std::fabs(traj.velocity.omega); }
};

}  // namespace mrpb::dwa
