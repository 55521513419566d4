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
      for (int j = 1; j < steps; ++j) out.push_back({last.x + j * sx, last.y + j * sy, plan[i].theta});
    }
    out.push_back(plan[i]);
  }
}

void MapGrid::resetTo(const mrpb::plugin::CostmapView& map) {
  width_ = map.width();
  height_ = map.height();
  const std::size_t n = static_cast<std::size_t>(width_) * height_;
  dist_.assign(n, static_cast<double>(n) + 1.0);
  marked_.assign(n, 0);
  queue_.clear();
  seeded_ = false;
}

void MapGrid::collectSeeds(const mrpb::plugin::CostmapView& map,
                           std::span<const mrpb_pose2> plan) {
  densifyPlan(plan, map.resolution(), dense_);
  seeds_.clear();
  for (const mrpb_pose2& p : dense_) {
    int mx, my;
    if (map.worldToMap(p.x, p.y, mx, my) && map.cost(mx, my) != MRPB_COST_UNKNOWN) {
      seeds_.push_back(my * width_ + mx);
    } else if (!seeds_.empty()) {
      break;
    }
  }
}

void MapGrid::seed(int index) {
  dist_[index] = 0.0;
  marked_[index] = 1;
  queue_.push_back(index);
  seeded_ = true;
}

void MapGrid::setTargetCells(const mrpb::plugin::CostmapView& map,
                             std::span<const mrpb_pose2> plan) {
  resetTo(map);
  collectSeeds(map, plan);
  for (int s : seeds_) seed(s);
  propagate(map);
}

void MapGrid::setLocalGoal(const mrpb::plugin::CostmapView& map,
                           std::span<const mrpb_pose2> plan) {
  resetTo(map);
  collectSeeds(map, plan);
  if (!seeds_.empty()) seed(seeds_.back());
  propagate(map);
}

void MapGrid::propagate(const mrpb::plugin::CostmapView& map) {
  blocked_.resize(dist_.size());
  for (int my = 0; my < height_; ++my)
    for (int mx = 0; mx < width_; ++mx) {
      const std::uint8_t c = map.cost(mx, my);
      blocked_[my * width_ + mx] =
          c == MRPB_COST_INSCRIBED || c == MRPB_COST_LETHAL || c == MRPB_COST_UNKNOWN;
    }
  const double obstacle = obstacleCosts();
  // Marks `to`; an obstacle takes the obstacle value and is not expanded. In a FIFO wave of
  // unit steps the first visit already brings the shortest distance.
  auto visit = [&](int from, int to) {
    if (marked_[to]) return;
    marked_[to] = 1;
    if (blocked_[to]) {
      dist_[to] = obstacle;
      return;
    }
    dist_[to] = dist_[from] + 1.0;
    queue_.push_back(to);
  };
  // queue_ is a FIFO read from `head`: every cell enters it at most once (seeds may repeat).
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const int c = queue_[head];
    const int cx = c % width_, cy = c / width_;
    if (cx > 0) visit(c, c - 1);
    if (cx < width_ - 1) visit(c, c + 1);
    if (cy > 0) visit(c, c - width_);
    if (cy < height_ - 1) visit(c, c + width_);
  }
}

}  // namespace mrpb::dwa
