// Test grids for the global planner: builders, an exact brute-force inflation, brute-force
// shortest grid paths, and plan measurements. Written independently of the costmap module.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <queue>
#include <random>
#include <utility>
#include <vector>

#include "mrpb/geometry.hpp"
#include "mrpb/grid.hpp"
#include "synthetic_grids.hpp"

namespace mrpb::testing {

inline CostGrid freeGrid(int w, int h, double res, double ox = 0.0, double oy = 0.0) {
  return CostGrid(gridInfo(w, h, res, ox, oy), kCostFree);
}

// Cells [x0, x1) x [y0, y1), clipped to the grid.
inline void fillRect(CostGrid& g, int x0, int y0, int x1, int y1, std::uint8_t v) {
  for (int y = std::max(0, y0); y < std::min(g.info.height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(g.info.width, x1); ++x) g.at(x, y) = v;
  }
}

// The outer ring of cells lethal, as the planner sees it.
inline void outline(CostGrid& g) {
  const int w = g.info.width, h = g.info.height;
  fillRect(g, 0, 0, w, 1, kCostLethal);
  fillRect(g, 0, h - 1, w, h, kCostLethal);
  fillRect(g, 0, 0, 1, h, kCostLethal);
  fillRect(g, w - 1, 0, w, h, kCostLethal);
}

// World centre of a cell, as a pose.
inline Pose2 cellPose(const CostGrid& g, int x, int y, double theta = 0.0) {
  return {g.info.mapToWorldX(x), g.info.mapToWorldY(y), theta};
}

inline std::uint8_t costAt(const CostGrid& g, const Pose2& p) {
  return g.at(g.info.worldToMapX(p.x), g.info.worldToMapY(p.y));
}

struct InflationSpec {
  double inscribed_radius = 0.18;  // m
  double inflation_radius = 0.5;   // m
  double cost_scaling = 10.0;      // 1/m
};

// costmap_2d's inflation by brute force: every cell within the inflation radius of a lethal
// cell takes max(its cost, C(d)) with d the exact distance (cells) to the nearest lethal cell.
inline void inflate(CostGrid& g, const InflationSpec& spec = {}) {
  const double res = g.info.resolution;
  const int r = static_cast<int>(std::ceil(spec.inflation_radius / res));
  const int w = g.info.width, h = g.info.height;
  std::vector<double> dist(g.data.size(), std::numeric_limits<double>::infinity());
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (g.at(x, y) != kCostLethal) continue;
      for (int j = std::max(0, y - r); j <= std::min(h - 1, y + r); ++j) {
        for (int i = std::max(0, x - r); i <= std::min(w - 1, x + r); ++i) {
          double& d = dist[g.info.index(i, j)];
          d = std::min(d, std::sqrt(static_cast<double>((i - x) * (i - x) + (j - y) * (j - y))));
        }
      }
    }
  }
  for (std::size_t n = 0; n < g.data.size(); ++n) {
    const double d = dist[n];
    if (d > r) continue;
    std::uint8_t c = 0;
    if (d == 0.0) {
      c = kCostLethal;
    } else if (d * res <= spec.inscribed_radius) {
      c = kCostInscribed;
    } else {
      c = static_cast<std::uint8_t>(
          std::floor(252.0 * std::exp(-spec.cost_scaling * (d * res - spec.inscribed_radius))));
    }
    if (g.data[n] == kCostUnknown && c < kCostInscribed) continue;
    if (g.data[n] == kCostUnknown || c > g.data[n]) g.data[n] = c;
  }
}

// Random discs and boxes of lethal cells.
inline void scatterObstacles(CostGrid& g, std::mt19937& rng, int count) {
  std::uniform_int_distribution<int> ux(0, g.info.width - 1), uy(0, g.info.height - 1), size(2, 8),
      kind(0, 1);
  for (int k = 0; k < count; ++k) {
    const int cx = ux(rng), cy = uy(rng), s = size(rng);
    if (kind(rng) == 0) {
      fillRect(g, cx - s, cy - s / 2, cx + s, cy + s / 2 + 1, kCostLethal);
    } else {
      for (int y = cy - s; y <= cy + s; ++y) {
        for (int x = cx - s; x <= cx + s; ++x) {
          if (g.info.contains(x, y) && std::hypot(x - cx, y - cy) <= s) g.at(x, y) = kCostLethal;
        }
      }
    }
  }
}

// Shortest path length (m) between two cells over cells passing `ok`, 8-connected, a diagonal
// step only where both cells beside it pass too (no corner cutting). nullopt if disconnected.
inline std::optional<double> shortestGridPath(const CostGrid& g, int sx, int sy, int gx, int gy,
                                              const std::function<bool(std::uint8_t)>& ok) {
  const int w = g.info.width;
  const auto pass = [&](int x, int y) { return g.info.contains(x, y) && ok(g.at(x, y)); };
  std::vector<double> dist(g.data.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[g.info.index(sx, sy)] = 0.0;
  open.emplace(0.0, g.info.index(sx, sy));
  while (!open.empty()) {
    const auto [d, n] = open.top();
    open.pop();
    if (d > dist[n]) continue;
    const int x = static_cast<int>(n % w), y = static_cast<int>(n / w);
    if (x == gx && y == gy) return d * g.info.resolution;
    for (int j = -1; j <= 1; ++j) {
      for (int i = -1; i <= 1; ++i) {
        if ((i == 0 && j == 0) || !pass(x + i, y + j)) continue;
        if (i != 0 && j != 0 && (!pass(x + i, y) || !pass(x, y + j))) continue;
        const std::size_t m = g.info.index(x + i, y + j);
        const double nd = d + ((i != 0 && j != 0) ? std::sqrt(2.0) : 1.0);
        if (nd < dist[m]) {
          dist[m] = nd;
          open.emplace(nd, m);
        }
      }
    }
  }
  return std::nullopt;
}

// Whether two cells are joined by 4-connected steps over cells passing `ok`.
inline bool connected4(const CostGrid& g, int sx, int sy, int gx, int gy,
                       const std::function<bool(std::uint8_t)>& ok) {
  std::vector<std::uint8_t> seen(g.data.size(), 0);
  std::vector<std::pair<int, int>> stack{{sx, sy}};
  seen[g.info.index(sx, sy)] = 1;
  while (!stack.empty()) {
    const auto [x, y] = stack.back();
    stack.pop_back();
    if (x == gx && y == gy) return true;
    for (const auto& [i, j] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int nx = x + i, ny = y + j;
      if (!g.info.contains(nx, ny) || seen[g.info.index(nx, ny)] || !ok(g.at(nx, ny))) continue;
      seen[g.info.index(nx, ny)] = 1;
      stack.emplace_back(nx, ny);
    }
  }
  return false;
}

inline double pathLength(const std::vector<Pose2>& plan) {
  double s = 0.0;
  for (std::size_t i = 1; i < plan.size(); ++i) s += distance(plan[i - 1], plan[i]);
  return s;
}

}  // namespace mrpb::testing
