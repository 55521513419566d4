#include "global_planner_path.hpp"

#include <algorithm>
#include <cmath>

namespace mrpb::nav {
namespace {

// The descent moves this far (cells) per step.
constexpr double kStep = 0.5;

// The gradient cache's window is 2^kCacheBits cells on a side.
constexpr int kCacheBits = 6;
constexpr int kCacheMask = (1 << kCacheBits) - 1;

float potentialAt(const CellCosts& costs, const std::vector<float>& pot, Cell c) {
  return costs.inside(c.x, c.y) ? pot[costs.index(c.x, c.y)] : kPotentialUnreached;
}

// A cell a pose may lie in: reached by the wavefront and passable. (clearEndpoint gives
// potentials to lethal cells near the goal, so reached alone is not enough.)
bool standable(const CellCosts& costs, const std::vector<float>& pot, Cell c) {
  return potentialAt(costs, pot, c) < kPotentialUnreached && costs.passable(costs.index(c.x, c.y));
}

// The cell whose centre is nearest to a point.
Cell containing(Vec2 p) {
  return {static_cast<int>(std::floor(p.x + 0.5)), static_cast<int>(std::floor(p.y + 0.5))};
}

bool blockReached(const CellCosts& costs, const std::vector<float>& pot, Cell c) {
  for (int j = -1; j <= 1; ++j) {
    for (int i = -1; i <= 1; ++i) {
      if (!(potentialAt(costs, pot, {c.x + i, c.y + j}) < kPotentialUnreached)) return false;
    }
  }
  return true;
}

// The standable cell of lowest potential among the 8 neighbours of c (and c itself when
// with_centre), scanned row by row; the first of equals wins. Returns c when none qualifies.
Cell lowestNeighbour(const CellCosts& costs, const std::vector<float>& pot, Cell c,
                     bool with_centre) {
  Cell best = c;
  float best_pot =
      with_centre && standable(costs, pot, c) ? potentialAt(costs, pot, c) : kPotentialUnreached;
  for (int j = -1; j <= 1; ++j) {
    for (int i = -1; i <= 1; ++i) {
      const Cell n{c.x + i, c.y + j};
      if ((i == 0 && j == 0) || !standable(costs, pot, n)) continue;
      const float p = potentialAt(costs, pot, n);
      if (p < best_pot) {
        best_pot = p;
        best = n;
      }
    }
  }
  return best;
}

}  // namespace

void PathTracer::startCall() {
  if (cache_.empty()) cache_.resize(std::size_t{1} << (2 * kCacheBits));
  has_block_ = false;
  if (++generation_ == 0) {
    for (CachedGradient& e : cache_) e.stamp = 0;
    generation_ = 1;
  }
}

// Normalised descent direction at a reached cell: central differences over the reached
// 4-neighbours (one-sided where a neighbour is unreached).
Vec2 PathTracer::cellGradient(const CellCosts& costs, const std::vector<float>& pot, Cell c) {
  const std::size_t n = costs.index(c.x, c.y);
  CachedGradient& e =
      cache_[static_cast<std::size_t>((c.x & kCacheMask) | (c.y & kCacheMask) << kCacheBits)];
  if (e.stamp == generation_ && e.cell == n) return e.gradient;
  const float cv = pot[n];
  const auto side = [&](int i, int j) {
    const float p = potentialAt(costs, pot, {c.x + i, c.y + j});
    return p < kPotentialUnreached ? p - cv : 0.0f;
  };
  const float gx = side(-1, 0) - side(1, 0);
  const float gy = side(0, -1) - side(0, 1);
  const float norm = std::sqrt(gx * gx + gy * gy);
  e.gradient = norm > 0.0f ? Vec2{gx / norm, gy / norm} : Vec2{};
  e.cell = static_cast<std::uint32_t>(n);
  e.stamp = generation_;
  return e.gradient;
}

// Bilinear interpolation of the cell gradients at the four cells whose centres surround the
// point c + (dx, dy), dx and dy in [0, 1).
Vec2 PathTracer::interpolatedGradient(const CellCosts& costs, const std::vector<float>& pot, Cell c,
                                      double dx, double dy) {
  if (!has_block_ || block_ != c) {
    block_gradients_ = {cellGradient(costs, pot, c), cellGradient(costs, pot, {c.x + 1, c.y}),
                        cellGradient(costs, pot, {c.x, c.y + 1}),
                        cellGradient(costs, pot, {c.x + 1, c.y + 1})};
    block_ = c;
    has_block_ = true;
  }
  const auto& [g00, g10, g01, g11] = block_gradients_;
  const auto lerp2 = [&](double a00, double a10, double a01, double a11) {
    return (1.0 - dy) * ((1.0 - dx) * a00 + dx * a10) + dy * ((1.0 - dx) * a01 + dx * a11);
  };
  return {lerp2(g00.x, g10.x, g01.x, g11.x), lerp2(g00.y, g10.y, g01.y, g11.y)};
}

bool PathTracer::gradientPath(const CellCosts& costs, const std::vector<float>& pot, Vec2 start,
                              Vec2 goal, std::vector<Vec2>& path, std::string& why) {
  startCall();
  path.clear();
  Cell c{static_cast<int>(std::floor(goal.x)), static_cast<int>(std::floor(goal.y))};
  double dx = goal.x - c.x, dy = goal.y - c.y;
  const std::size_t max_steps = 4 * costs.size();
  for (std::size_t step = 0; step < max_steps; ++step) {
    const Vec2 p{c.x + dx, c.y + dy};
    if (std::abs(p.x - start.x) < 0.5 && std::abs(p.y - start.y) < 0.5) {
      path.push_back(start);
      return true;
    }
    path.push_back(p);
    const std::size_t k = path.size();
    const bool oscillation =
        k > 2 && path[k - 1].x == path[k - 3].x && path[k - 1].y == path[k - 3].y;
    bool jump = oscillation || !blockReached(costs, pot, c);
    Cell next = c;
    double ndx = 0.0, ndy = 0.0;
    if (!jump) {
      const Vec2 g = interpolatedGradient(costs, pot, c, dx, dy);
      if (g.x == 0.0 && g.y == 0.0) {
        why = "zero gradient of the potential";
        return false;
      }
      const double s = kStep / std::hypot(g.x, g.y);
      ndx = dx + g.x * s;
      ndy = dy + g.y * s;
      next.x += static_cast<int>(std::floor(ndx));
      next.y += static_cast<int>(std::floor(ndy));
      ndx -= std::floor(ndx);
      ndy -= std::floor(ndy);
      // A step into a cell a pose may not lie in (a corner cut) takes the fallback instead.
      jump = !standable(costs, pot, containing({next.x + ndx, next.y + ndy}));
    }
    if (jump) {
      next = lowestNeighbour(costs, pot, c, true);
      ndx = ndy = 0.0;
      if (!standable(costs, pot, next)) {
        why = "the gradient descent left the reached cells";
        return false;
      }
      // Every reached cell but the start's seeds has a lower neighbour, so this is the seed
      // block. (global_planner only stops within half a cell of the start and oscillates here
      // when the seeds are equal or the start lies on the map's inner edge.)
      if (next == c) {
        path.push_back(start);
        return true;
      }
    }
    c = next;
    dx = ndx;
    dy = ndy;
  }
  why = "the gradient descent did not reach the start";
  return false;
}

bool PathTracer::gridPath(const CellCosts& costs, const std::vector<float>& pot, Vec2 start,
                          Vec2 goal, std::vector<Vec2>& path, std::string& why) {
  path.assign(1, goal);
  const Cell target = containing(start);
  Cell c = containing(goal);
  const std::size_t max_steps = 4 * costs.size();
  for (std::size_t step = 0; step < max_steps; ++step) {
    // Strict descent: only the start's seeds have no lower neighbour (see gradientPath).
    const Cell next = lowestNeighbour(costs, pot, c, true);
    if (c == target || next == c) {
      path.push_back(start);
      return true;
    }
    c = next;
    if (!(c == target)) path.push_back({static_cast<double>(c.x), static_cast<double>(c.y)});
  }
  why = "the grid descent did not reach the start";
  return false;
}

}  // namespace mrpb::nav
