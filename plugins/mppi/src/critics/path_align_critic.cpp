#include "mrpb/mppi/critics/path_align_critic.hpp"

#include <algorithm>
#include <cmath>

namespace mrpb::mppi {

namespace {

// The path point whose arc length is nearest `distance`, searching forward from `from` (the
// distances only grow along a rollout).
int nearestByArc(const LocalPath& path, int last, float distance, int from) {
  int i = from;
  while (i < last && path.arc[i + 1] <= distance) ++i;
  if (i < last && path.arc[i + 1] - distance < distance - path.arc[i]) ++i;
  return i;
}

// Whether obstacles block too much of the path up to `furthest` to follow it.
bool pathBlocked(const std::vector<bool>& valid, int furthest, double max_ratio) {
  int invalid = 0;
  for (int i = 0; i < furthest; ++i) invalid += valid[i] ? 0 : 1;
  return invalid > 2 && invalid > max_ratio * furthest;
}

}  // namespace

void PathAlignCritic::score(CriticData& data) const {
  if (data.path.length < p_.path_align_threshold_to_consider) return;
  const int furthest = data.furthestReached();
  if (furthest < p_.path_align_offset_from_furthest) return;
  const std::vector<bool>& valid = data.pathValid();
  if (pathBlocked(valid, furthest, p_.path_align_max_path_occupancy_ratio)) return;
  const Rollouts& r = data.rollouts;
  const LocalPath& path = data.path;
  // Only the path before the furthest point reached.
  const int last = std::min(furthest, static_cast<int>(valid.size())) - 1;
  const int step = p_.path_align_point_step;
  const float weight = static_cast<float>(p_.path_align_weight);
  for (int k = 0; k < r.batch(); ++k) {
    float travelled = 0.0f, summed = 0.0f;
    int samples = 0, nearest = 0;
    for (int j = step; j < r.steps(); j += step) {
      const float dx = r.x(k, j) - r.x(k, j - step), dy = r.y(k, j) - r.y(k, j - step);
      travelled += std::sqrt(dx * dx + dy * dy);
      nearest = nearestByArc(path, last, travelled, nearest);
      if (!valid[nearest]) continue;
      const float ex = path.x[nearest] - r.x(k, j), ey = path.y[nearest] - r.y(k, j);
      summed += std::sqrt(ex * ex + ey * ey);
      ++samples;
    }
    if (samples > 0) data.costs[k] += weight * summed / static_cast<float>(samples);
  }
}

}  // namespace mrpb::mppi
