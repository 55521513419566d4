#include "mrpb/teb/obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mrpb/plugin/costmap_view.hpp"

namespace mrpb::teb {

std::vector<Vec2> costmapObstacles(const mrpb_costmap_view& costmap, const Pose2& robot,
                                   double behind_robot_dist) {
  const plugin::CostmapView map(costmap);
  const double hx = std::cos(robot.theta), hy = std::sin(robot.theta);
  const double behind_sq = behind_robot_dist * behind_robot_dist;
  std::vector<Vec2> obstacles;
  for (int j = 0; j < map.height() - 1; ++j) {
    for (int i = 0; i < map.width() - 1; ++i) {
      if (map.cost(i, j) != MRPB_COST_LETHAL) continue;
      const Vec2 o{map.mapToWorldX(i), map.mapToWorldY(j)};
      const double dx = o.x - robot.x, dy = o.y - robot.y;
      if (dx * hx + dy * hy < 0.0 && dx * dx + dy * dy > behind_sq) continue;
      obstacles.push_back(o);
    }
  }
  return obstacles;
}

namespace {

// Obstacle indices bucketed by square cells (ascending within each cell), so that each pose's
// search visits rings of cells outward and stops once no unseen obstacle can matter: the
// brute-force pose x obstacle scan was 17 % of plan() (callgrind, narrow_graph).
class ObstacleGrid {
 public:
  ObstacleGrid(std::span<const Vec2> obstacles, double cell) : cell_(cell) {
    double x1 = std::numeric_limits<double>::lowest(), y1 = x1;
    for (const Vec2& o : obstacles) {
      x0_ = std::min(x0_, o.x);
      y0_ = std::min(y0_, o.y);
      x1 = std::max(x1, o.x);
      y1 = std::max(y1, o.y);
    }
    nx_ = static_cast<int>((x1 - x0_) / cell_) + 1;
    ny_ = static_cast<int>((y1 - y0_) / cell_) + 1;
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    for (const Vec2& o : obstacles) ++start_[cellOf(o) + 1];
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    index_.resize(obstacles.size());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (int k = 0; k < static_cast<int>(obstacles.size()); ++k)
      index_[fill[cellOf(obstacles[k])]++] = k;
  }

  // Cell coordinates of p, or false when p is so far outside that no obstacle is within reach.
  bool locate(const Vec2& p, double reach, int& cx, int& cy) const {
    const double fx = std::floor((p.x - x0_) / cell_), fy = std::floor((p.y - y0_) / cell_);
    const double margin = reach / cell_ + 1.0;
    if (!std::isfinite(fx) || !std::isfinite(fy)) return false;
    if (fx < -margin || fy < -margin || fx > nx_ + margin || fy > ny_ + margin) return false;
    cx = static_cast<int>(fx);
    cy = static_cast<int>(fy);
    return true;
  }

  // Calls visit(k) for the obstacles of the cells at Chebyshev distance r from (cx, cy).
  template <class F>
  void forEachInRing(int cx, int cy, int r, F&& visit) const {
    for (int j = cy - r; j <= cy + r; ++j) {
      if (j < 0 || j >= ny_) continue;
      const int step = (j == cy - r || j == cy + r) ? 1 : 2 * r;  // full rows, else the ends
      for (int i = cx - r; i <= cx + r; i += step) {
        if (i < 0 || i >= nx_) continue;
        const int c = j * nx_ + i;
        for (int q = start_[c]; q < start_[c + 1]; ++q) visit(index_[q]);
      }
    }
  }

  // Whether the rings 0..r around (cx, cy) hold every cell.
  bool covers(int cx, int cy, int r) const {
    return cx - r <= 0 && cy - r <= 0 && cx + r >= nx_ - 1 && cy + r >= ny_ - 1;
  }

  // A lower bound on the distance from p (in cell (cx, cy)) to any obstacle outside the rings
  // 0..r, with a margin for the rounding of the cell assignment.
  double unseenDistance(const Vec2& p, int cx, int cy, int r) const {
    const double left = p.x - (x0_ + (cx - r) * cell_), right = x0_ + (cx + r + 1) * cell_ - p.x;
    const double low = p.y - (y0_ + (cy - r) * cell_), high = y0_ + (cy + r + 1) * cell_ - p.y;
    return std::min({left, right, low, high}) - 1e-9 * (1.0 + cell_);
  }

 private:
  int cellOf(const Vec2& o) const {
    const int i = std::min(nx_ - 1, static_cast<int>((o.x - x0_) / cell_));
    const int j = std::min(ny_ - 1, static_cast<int>((o.y - y0_) / cell_));
    return j * nx_ + i;
  }

  double cell_;
  double x0_ = std::numeric_limits<double>::max(), y0_ = x0_;
  int nx_ = 0, ny_ = 0;
  std::vector<int> start_;  // CSR: obstacles of cell c are index_[start_[c] .. start_[c+1])
  std::vector<int> index_;
};

// The links of one pose, in the order of the brute-force scan: forced obstacles by index, then
// the nearest on the left, then on the right (the lower index on equal distances).
void associatePose(const ObstacleGrid& grid, std::span<const Vec2> obstacles, const Pose2& p,
                   int pose, double force_sq, double cutoff_sq, std::vector<ObstacleLink>& links) {
  int cx, cy;
  if (!grid.locate({p.x, p.y}, std::sqrt(cutoff_sq), cx, cy)) return;
  const double hx = std::cos(p.theta), hy = std::sin(p.theta);
  double left_sq = std::numeric_limits<double>::max(), right_sq = left_sq;
  int left = -1, right = -1;
  const std::size_t first_forced = links.size();
  const auto visit = [&](int k) {
    const double dx = obstacles[k].x - p.x, dy = obstacles[k].y - p.y;
    const double d_sq = dx * dx + dy * dy;
    if (d_sq < force_sq) {
      links.push_back({pose, k});
    } else if (d_sq <= cutoff_sq) {
      const bool is_left = hx * dy - hy * dx > 0.0;
      double& best = is_left ? left_sq : right_sq;
      int& best_k = is_left ? left : right;
      if (d_sq < best || (d_sq == best && k < best_k)) {
        best = d_sq;
        best_k = k;
      }
    }
  };
  for (int r = 0;; ++r) {
    grid.forEachInRing(cx, cy, r, visit);
    const double needed =
        std::max({force_sq, left >= 0 ? left_sq : cutoff_sq, right >= 0 ? right_sq : cutoff_sq});
    const double unseen = grid.unseenDistance({p.x, p.y}, cx, cy, r);
    if ((unseen > 0.0 && unseen * unseen > needed) || grid.covers(cx, cy, r)) break;
  }
  std::sort(links.begin() + static_cast<std::ptrdiff_t>(first_forced), links.end(),
            [](const ObstacleLink& a, const ObstacleLink& b) { return a.obstacle < b.obstacle; });
  if (left >= 0) links.push_back({pose, left});
  if (right >= 0) links.push_back({pose, right});
}

}  // namespace

std::vector<ObstacleLink> associateObstacles(const Band& band, std::span<const Vec2> obstacles,
                                             const AssociationDef& def) {
  const double force_sq = std::pow(def.min_obstacle_dist * def.force_inclusion_factor, 2);
  const double cutoff_sq = std::pow(def.min_obstacle_dist * def.cutoff_factor, 2);
  std::vector<ObstacleLink> links;
  if (obstacles.empty()) return links;
  // Half the forced radius: the rings up to ~0.8 m (forced plus the nearest on each side in a
  // corridor) then cover a few per cent of a 5.5 m costmap.
  const double forced = def.min_obstacle_dist * def.force_inclusion_factor;
  const double cell = forced > 0.0 ? 0.5 * forced : std::max(0.5 * std::sqrt(cutoff_sq), 0.1);
  const ObstacleGrid grid(obstacles, cell);
  for (int i = 1; i < band.size() - 1; ++i)
    associatePose(grid, obstacles, band.poses[i], i, force_sq, cutoff_sq, links);
  return links;
}

}  // namespace mrpb::teb
