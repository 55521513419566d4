#include "mrpb/mppi/critics/path_follow_critic.hpp"

#include <algorithm>

namespace mrpb::mppi {

void PathFollowCritic::score(CriticData& data) const {
  const LocalPath& path = data.path;
  if (path.size() < 2 || path.length < p_.path_follow_threshold_to_consider) return;
  const std::vector<bool>& valid = data.pathValid();
  const int last = path.size() - 1;
  int target = std::min(data.furthestReached() + p_.path_follow_offset_from_furthest, last);
  // Aim past a dynamic obstacle on the path, not into it.
  while (target < last - 1 && !valid[target]) ++target;
  const Rollouts& r = data.rollouts;
  const int end = r.steps() - 1;
  data.costs +=
      static_cast<float>(p_.path_follow_weight) *
      ((r.x.col(end) - path.x[target]).square() + (r.y.col(end) - path.y[target]).square()).sqrt();
}

}  // namespace mrpb::mppi
