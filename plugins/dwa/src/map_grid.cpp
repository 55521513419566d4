#include "mrpb/dwa/map_grid.hpp"

#include <cmath>

namespace mrpb::dwa {

void densifyPlan(std::span<const mrpb_pose2> plan, double resolution,
                 std::vector<mrpb_pose2>& out) {
  out.clear();
  if (plan.empty()) return;
  out.push_back(plan[0]);
  const double min_sq = resolution * resolution;
  for (std::size_t i = 1; i < plan.size(); ++i) {
    const mrpb_pose2& last = plan[i - 1];
    const double dx = plan[i].x - last.x, dy = plan[i].y - last.y;
    const double sq = dx * dx + dy * dy;
    if (sq > min_sq) {
      const int steps = static_cast<int>(std::ceil(std::sqrt(sq) / resolution));
      const double sx = dx / steps, sy = dy / steps;
      for (int j = 1; j < steps; ++j)
        out.push_back({last.x + j * sx, last.y + j * sy, plan[i].theta});
    }
    out.push_back(plan[i]);
  }
}

void MapGrid::resetTo(const mrpb::plugin::CostmapView& map) {
  width_ = map.width();
  height_ = map.height();
  const std::size_t n = static_cast<std::size_t>(width_ + 2) * (height_ + 2);
  dist_.assign(n, unreachableCellCosts());
  state_.assign(n, kVisited);
  for (int my = 0; my < height_; ++my)
    for (int mx = 0; mx < width_; ++mx) {
      const std::uint8_t c = map.cost(mx, my);
      const bool blocked =
          c == MRPB_COST_INSCRIBED || c == MRPB_COST_LETHAL || c == MRPB_COST_UNKNOWN;
      state_[padded(mx, my)] = blocked ? kBlocked : kOpen;
    }
  queue_.clear();
  seeded_ = false;
}

void MapGrid::collectSeeds(const mrpb::plugin::CostmapView& map, std::span<const mrpb_pose2> plan) {
  densifyPlan(plan, map.resolution(), dense_);
  seeds_.clear();
  for (const mrpb_pose2& p : dense_) {
    int mx, my;
    if (map.worldToMap(p.x, p.y, mx, my) && map.cost(mx, my) != MRPB_COST_UNKNOWN) {
      seeds_.push_back(padded(mx, my));
    } else if (!seeds_.empty()) {
      break;
    }
  }
}

void MapGrid::seed(int index) {
  dist_[index] = 0.0;
  state_[index] = kVisited;
  queue_.push_back(index);
  seeded_ = true;
}

void MapGrid::setTargetCells(const mrpb::plugin::CostmapView& map,
                             std::span<const mrpb_pose2> plan) {
  resetTo(map);
  collectSeeds(map, plan);
  for (int s : seeds_) seed(s);
  propagate();
}

void MapGrid::setLocalGoal(const mrpb::plugin::CostmapView& map, std::span<const mrpb_pose2> plan) {
  resetTo(map);
  collectSeeds(map, plan);
  if (!seeds_.empty()) seed(seeds_.back());
  propagate();
}

void MapGrid::propagate() {
  const double obstacle = obstacleCosts();
  const int row = width_ + 2;
  // An obstacle takes the obstacle value and is not expanded. In a FIFO wave of unit steps the
  // first visit already brings the shortest distance.
  auto visit = [&](int from, int to) {
    const State s = state_[to];
    if (s == kVisited) return;
    state_[to] = kVisited;
    if (s == kBlocked) {
      dist_[to] = obstacle;
      return;
    }
    dist_[to] = dist_[from] + 1.0;
    queue_.push_back(to);
  };
  // queue_ is a FIFO read from `head`: every cell enters it at most once (seeds may repeat).
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const int c = queue_[head];
    visit(c, c - 1);
    visit(c, c + 1);
    visit(c, c - row);
    visit(c, c + row);
  }
}

}  // namespace mrpb::dwa
