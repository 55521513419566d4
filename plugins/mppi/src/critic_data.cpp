#include "mrpb/mppi/critic_data.hpp"

#include <algorithm>

namespace mrpb::mppi {

namespace {

int furthestReachedBy(const Rollouts& r, const LocalPath& path) {
  const int n = path.size(), last = r.steps() - 1;
  if (n == 0 || last < 1) return 0;
  const Eigen::ArrayXf travelled = ((r.x.rightCols(last) - r.x.leftCols(last)).square() +
                                    (r.y.rightCols(last) - r.y.leftCols(last)).square())
                                       .sqrt()
                                       .rowwise()
                                       .sum();
  int furthest = 0;
  for (int k = 0; k < r.batch() && furthest < n - 1; ++k) {
    // A rollout cannot have reached a path point further along than its own length.
    const auto reach = std::lower_bound(path.arc.data(), path.arc.data() + n, travelled[k]);
    const int reachable = std::min(static_cast<int>(reach - path.arc.data()), n - 1);
    Eigen::Index nearest = 0;
    ((path.x.head(reachable + 1) - r.x(k, last)).square() +
     (path.y.head(reachable + 1) - r.y(k, last)).square())
        .minCoeff(&nearest);
    furthest = std::max(furthest, static_cast<int>(nearest));
  }
  return furthest;
}

}  // namespace

int CriticData::furthestReached() {
  if (!furthest_) furthest_ = furthestReachedBy(rollouts, path);
  return *furthest_;
}

const std::vector<bool>& CriticData::pathValid() {
  if (!path_valid_) {
    std::vector<bool> valid(static_cast<std::size_t>(std::max(path.size() - 1, 0)));
    for (std::size_t i = 0; i < valid.size(); ++i) {
      const int cell = map.index(path.x[i], path.y[i]);
      if (cell < 0) continue;
      const std::uint8_t cost = map.cost(cell);
      valid[i] = cost < MRPB_COST_INSCRIBED || cost == MRPB_COST_UNKNOWN;
    }
    path_valid_ = std::move(valid);
  }
  return *path_valid_;
}

}  // namespace mrpb::mppi
