#include "global_planner_wavefront.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <utility>

namespace mrpb::nav {
namespace {

constexpr float kInvSqrt2 = 0.70710678f;
constexpr std::uint16_t kValueBits = 0x1FE;  // a cell state without its pending flag

// Potential of a cell with cost c from its 4 neighbours' (west, east, south, north).
// Quadratic: the two-neighbour Eikonal update, its square root replaced by global_planner's
// polynomial fit; otherwise the cheapest neighbour plus c.
template <bool kQuadratic>
inline float cellPotential(float w, float e, float s, float n, float c) {
  const float tc = std::min(w, e);
  const float ta = std::min(s, n);
  if constexpr (!kQuadratic) {
    return std::min(ta, tc) + c;
  } else {
    const float lo = std::min(ta, tc);
    const float dc = std::abs(tc - ta);
    if (dc >= c) return lo + c;
    const float d = dc / c;
    return lo + c * (-0.2301f * d * d + 0.5307f * d + 0.7040f);
  }
}

template <bool kQuadratic>
inline float cellPotential(const float* pot, float c, std::size_t n, std::size_t nx) {
  return cellPotential<kQuadratic>(pot[n - 1], pot[n + 1], pot[n - nx], pot[n + nx], c);
}

// Both planner modes' cycle budget (global_planner passes 2 nx ny).
std::size_t cycleLimit(const CellCosts& costs) {
  return 2 * static_cast<std::size_t>(costs.width) * static_cast<std::size_t>(costs.height);
}

// Offset of the cost table in Band::lut.
constexpr std::size_t kCostTable = 512;

// One cycle's view of the grid and of the two blocks it pushes to. Kept in locals (not members)
// so that the compiler can hold the block tops in registers.
struct Band {
  std::uint16_t* state;
  // Two tables over the cell states, in one array to keep a register free: first kInvSqrt2
  // times the cost (infinite for the pending and the lethal states, which are never queued),
  // then at kCostTable the cost.
  const float* lut;
  float* pot;
  std::size_t nx;
  float threshold;
  // Where the next cell queued in the next and in the over block goes.
  std::uint32_t* next_top;
  std::uint32_t* over_top;
};

// The cell updates below are branch-free: whether a cell is lowered, which of its neighbours
// are queued and in which block are data-dependent coin flips that branch prediction misses.
// Without the branches a plan takes half the time, for more instructions.

// Queues at `top` (returned advanced) the neighbours of cell n, whose potentials are `around`,
// that n's new potential p may lower, if n was `lowered`. Every neighbour is written at `top`
// and kept only when queued: a block always has room for one more cell, as the outer ring is
// never queued.
inline std::uint32_t* queueAround(Band& b, std::size_t n, float p,
                                  const std::array<float, 4>& around, std::uint32_t* top,
                                  bool lowered) {
  const std::array<std::size_t, 4> cells{n - 1, n + 1, n - b.nx, n + b.nx};
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t m = cells[k];
    const std::uint16_t s = b.state[m];
    const std::uint16_t queued = lowered & (around[k] > p + b.lut[s]);
    *top = static_cast<std::uint32_t>(m);
    top += queued;
    b.state[m] = s | queued;
  }
  return top;
}

// Lowers cell n's potential from its neighbours; neighbours that this may lower in turn are
// queued in this band (below the threshold) or the next one.
template <bool kQuadratic>
inline void updateCell(Band& b, std::size_t n) {
  const float* q = b.pot + n;
  const std::array<float, 4> around{q[-1], q[1], q[-static_cast<std::ptrdiff_t>(b.nx)], q[b.nx]};
  const float p = cellPotential<kQuadratic>(around[0], around[1], around[2], around[3],
                                            b.lut[kCostTable + b.state[n]]);
  const float old = b.pot[n];
  const bool lowered = p < old;
  b.pot[n] = lowered ? p : old;
  const bool now = p < b.threshold;
  std::uint32_t* top = queueAround(b, n, p, around, now ? b.next_top : b.over_top, lowered);
  b.next_top = now ? top : b.next_top;
  b.over_top = now ? b.over_top : top;
}

}  // namespace

void buildCellCosts(const CostGrid& costmap, const GlobalPlannerDef& def, int robot_x, int robot_y,
                    CellCosts& out) {
  const float lethal = static_cast<float>(def.lethal_cost);
  for (int c = 0; c < 256; ++c) {
    const bool mapped = c < def.lethal_cost - 1 || (def.allow_unknown && c == kCostUnknown);
    out.table[2 * c] =
        mapped ? std::min(static_cast<float>(c * def.cost_factor + def.neutral_cost), lethal - 1.0f)
               : lethal;
    out.table[2 * c + CellCosts::kPending] = out.table[2 * c];
  }
  const int w = costmap.info.width, h = costmap.info.height;
  out.width = w;
  out.height = h;
  out.lethal = lethal;
  out.neutral = static_cast<float>(def.neutral_cost);
  out.state.resize(costmap.data.size());
  std::transform(costmap.data.begin(), costmap.data.end(), out.state.begin(),
                 [](std::uint8_t v) { return static_cast<std::uint16_t>(2 * v); });
  out.state[out.index(robot_x, robot_y)] = 2 * kCostFree;
  constexpr std::uint16_t kLethalState = 2 * kCostLethal;
  // kCostLethal maps to lethal for every lethal_cost (it is never below lethal_cost - 1).
  for (int x = 0; x < w; ++x) {
    out.state[out.index(x, 0)] = kLethalState;
    out.state[out.index(x, h - 1)] = kLethalState;
  }
  for (int y = 0; y < h; ++y) {
    out.state[out.index(0, y)] = kLethalState;
    out.state[out.index(w - 1, y)] = kLethalState;
  }
}

bool Wavefront::propagate(CellCosts& costs, const GlobalPlannerDef& def, double start_x,
                          double start_y, int goal_x, int goal_y, std::vector<float>& potential) {
  potential.assign(costs.size(), kPotentialUnreached);
  float* pot = potential.data();
  if (def.use_dijkstra) {
    const std::size_t goal = costs.index(goal_x, goal_y);
    return def.use_quadratic ? dijkstra<true>(costs, start_x, start_y, goal, pot)
                             : dijkstra<false>(costs, start_x, start_y, goal, pot);
  }
  return def.use_quadratic ? astar<true>(costs, start_x, start_y, goal_x, goal_y, pot)
                           : astar<false>(costs, start_x, start_y, goal_x, goal_y, pot);
}

std::size_t Wavefront::seedDijkstra(CellCosts& costs, double start_x, double start_y, float* pot) {
  const int kx = static_cast<int>(start_x), ky = static_cast<int>(start_y);
  // Sub-cell offsets rounded to 1/100 cell, as global_planner does.
  const float dx = std::floor(static_cast<float>(start_x - kx) * 100.0f + 0.5f) / 100.0f;
  const float dy = std::floor(static_cast<float>(start_y - ky) * 100.0f + 0.5f) / 100.0f;
  const float two_neutral = 2.0f * costs.neutral;
  const std::array<std::pair<std::array<int, 2>, float>, 4> block{{
      {{0, 0}, two_neutral * dx * dy},
      {{1, 0}, two_neutral * (1 - dx) * dy},
      {{0, 1}, two_neutral * dx * (1 - dy)},
      {{1, 1}, two_neutral * (1 - dx) * (1 - dy)},
  }};
  // Unlike global_planner, a lethal cell of the block is not seeded, so that the path never
  // descends into it.
  for (const auto& [d, value] : block) {
    const std::size_t i = costs.index(kx + d[0], ky + d[1]);
    if (costs.passable(i)) pot[i] = value;
  }
  constexpr std::array<std::array<int, 2>, 8> kRing{
      {{2, 0}, {-1, 0}, {-1, 1}, {2, 1}, {0, -1}, {1, -1}, {0, 2}, {1, 2}}};
  std::size_t queued = 0;
  for (const auto& d : kRing) {
    const int x = kx + d[0], y = ky + d[1];
    if (!costs.inside(x, y)) continue;
    const std::size_t i = costs.index(x, y);
    if ((costs.state[i] & CellCosts::kPending) != 0 || !costs.passable(i)) continue;
    blocks_[queued++] = static_cast<std::uint32_t>(i);
    costs.state[i] |= CellCosts::kPending;
  }
  return queued;
}

template <bool kQuadratic>
bool Wavefront::dijkstra(CellCosts& costs, double start_x, double start_y, std::size_t goal,
                         float* pot) {
  const std::size_t ns = costs.size();
  if (block_cells_ != ns) {
    // Not value-initialised: only the pages the blocks reach are ever touched.
    blocks_.reset(new std::uint32_t[3 * ns]);
    block_cells_ = ns;
  }
  std::array<float, kCostTable + 512> lut{};
  for (std::size_t s = 0; s < costs.table.size(); ++s) {
    const bool closed = (s & CellCosts::kPending) != 0 || !(costs.table[s] < costs.lethal);
    lut[s] = closed ? std::numeric_limits<float>::infinity() : kInvSqrt2 * costs.table[s];
    lut[kCostTable + s] = costs.table[s];
  }
  std::uint32_t* current = blocks_.get();
  std::uint32_t* next = current + ns;
  std::uint32_t* over = next + ns;
  const std::uint32_t* current_top = current + seedDijkstra(costs, start_x, start_y, pot);
  Band b{};
  b.state = costs.state.data();
  b.lut = lut.data();
  b.pot = pot;
  b.nx = static_cast<std::size_t>(costs.width);
  b.threshold = costs.lethal;
  b.next_top = next;
  b.over_top = over;
  // Unrolled: the loop control cost as much as the clearing.
  const auto clear = [&](const std::uint32_t* block, const std::uint32_t* top) {
#pragma GCC unroll 4
    for (const std::uint32_t* c = block; c != top; ++c) b.state[*c] &= kValueBits;
  };
  // Only the current and the over block hold cells between cycles.
  const auto finish = [&](bool reached) {
    clear(current, current_top);
    clear(over, b.over_top);
    return reached;
  };
  const float increment = 2.0f * costs.neutral;
  const std::size_t cycles = cycleLimit(costs);
  for (std::size_t cycle = 0; cycle < cycles; ++cycle) {
    // The next block is empty here.
    if (current_top == current) return false;
    clear(current, current_top);
    for (const std::uint32_t* c = current; c != current_top; ++c) updateCell<kQuadratic>(b, *c);
    current_top = b.next_top;
    std::swap(current, next);
    b.next_top = next;
    if (current_top == current) {
      b.threshold += increment;
      current_top = b.over_top;
      std::swap(current, over);
      b.over_top = over;
    }
    if (pot[goal] < kPotentialUnreached) return finish(true);
  }
  return finish(false);
}

template <bool kQuadratic>
bool Wavefront::astar(const CellCosts& costs, double start_x, double start_y, int goal_x,
                      int goal_y, float* pot) {
  const std::size_t nx = static_cast<std::size_t>(costs.width);
  const std::size_t start =
      costs.index(static_cast<int>(std::lround(start_x)), static_cast<int>(std::lround(start_y)));
  const std::size_t goal = costs.index(goal_x, goal_y);
  heap_.clear();
  pot[start] = 0.0f;
  heap_.emplace_back(0.0f, static_cast<std::uint32_t>(start));
  const auto later = std::greater<>{};
  const std::size_t cycles = cycleLimit(costs);
  for (std::size_t cycle = 0; !heap_.empty() && cycle < cycles; ++cycle) {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const std::size_t i = heap_.back().second;
    heap_.pop_back();
    if (i == goal) return true;
    for (const std::size_t m : {i + 1, i - 1, i + nx, i - nx}) {
      // Outer-ring cells are lethal, so m never leaves the grid.
      if (pot[m] < kPotentialUnreached || !costs.passable(m)) continue;
      pot[m] = kQuadratic ? cellPotential<true>(pot, costs.cost(m), m, nx) : pot[i] + costs.cost(m);
      const int x = static_cast<int>(m % nx), y = static_cast<int>(m / nx);
      const float h =
          static_cast<float>(std::abs(goal_x - x) + std::abs(goal_y - y)) * costs.neutral;
      heap_.emplace_back(pot[m] + h, static_cast<std::uint32_t>(m));
      std::push_heap(heap_.begin(), heap_.end(), later);
    }
  }
  return false;
}

void clearEndpoint(const CostGrid& costmap, const CellCosts& costs, bool quadratic, int goal_x,
                   int goal_y, int s, std::vector<float>& potential) {
  const std::size_t nx = static_cast<std::size_t>(costs.width);
  for (int i = -s; i <= s; ++i) {
    for (int j = -s; j <= s; ++j) {
      const int x = goal_x + i, y = goal_y + j;
      if (x < 1 || y < 1 || x > costs.width - 2 || y > costs.height - 2) continue;
      const std::size_t n = costs.index(x, y);
      if (potential[n] < kPotentialUnreached) continue;
      const float c = static_cast<float>(costmap.data[n]) + costs.neutral;
      potential[n] = quadratic ? cellPotential<true>(potential.data(), c, n, nx)
                               : cellPotential<false>(potential.data(), c, n, nx);
    }
  }
}

}  // namespace mrpb::nav
