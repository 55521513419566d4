// The potential propagation of the global planner (global_planner's DijkstraExpansion and
// AStarExpansion with its potential calculators), over planner cell costs.
//
// Coordinates passed as doubles are "offset" map coordinates: cell (i, j) has its centre at
// (i, j), so a world point w maps to (w - origin) / resolution - 0.5.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "mrpb/global_planner.hpp"
#include "mrpb/grid.hpp"

namespace mrpb::nav {

// Planner cost of every cell of one costmap. Cells costing `lethal` cannot be entered. Held as
// each cell's costmap value and a table from values to costs: a value per cell is copied per
// plan instead of a float computed, and the wavefront's working set is smaller.
struct CellCosts {
  // A cell's state is its costmap value times 2 plus the wavefront's pending flag: one load
  // gives the wavefront both, and setting the flag is an or.
  static constexpr std::uint16_t kPending = 1;

  int width = 0;
  int height = 0;
  float lethal = 253.0f;
  float neutral = 50.0f;
  // From the costmap's values, the robot's cell free, the outer ring lethal.
  std::vector<std::uint16_t> state;
  std::array<float, 512> table{};  // planner cost of each state, pending or not

  std::size_t size() const { return state.size(); }
  float cost(std::size_t i) const { return table[state[i]]; }

  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
  }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  bool passable(std::size_t i) const { return cost(i) < lethal; }
};

// Maps costmap values to planner costs (50 + 3 c below lethal_cost - 1, unknown as the def
// says), frees the robot's cell and makes the outer ring of cells lethal (outline_map).
void buildCellCosts(const CostGrid& costmap, const GlobalPlannerDef& def, int robot_x, int robot_y,
                    CellCosts& out);

class Wavefront {
 public:
  // Fills `potential` from the start point (offset map coordinates) until the goal cell
  // (goal_x, goal_y) gets a potential; false if it never does. Dijkstra seeds the four cells
  // around the start point bilinearly; A* seeds the start cell.
  // The pending flags it sets in `costs` are all clear again when it returns.
  bool propagate(CellCosts& costs, const GlobalPlannerDef& def, double start_x, double start_y,
                 int goal_x, int goal_y, std::vector<float>& potential);

 private:
  template <bool kQuadratic>
  bool dijkstra(CellCosts& costs, double start_x, double start_y, std::size_t goal,
                float* potential);
  // Seeds the potential around the start and queues the ring around the seeds in the first
  // block; returns how many cells it queued.
  std::size_t seedDijkstra(CellCosts& costs, double start_x, double start_y, float* potential);
  template <bool kQuadratic>
  bool astar(const CellCosts& costs, double start_x, double start_y, int goal_x, int goal_y,
             float* potential);

  // Dijkstra's three priority blocks (cell indices) of block_cells_ each, the first the one
  // seedDijkstra fills. A cell's pending flag keeps it from being queued twice, so a block never
  // holds more than every cell once. Lethal cells are never queued.
  std::unique_ptr<std::uint32_t[]> blocks_;
  std::size_t block_cells_ = 0;
  // A*'s open list: (f, cell) min-heap.
  std::vector<std::pair<float, std::uint32_t>> heap_;
};

// global_planner's clearEndpoint: gives every cell of the (2 s + 1)^2 block around the goal cell
// that the wavefront did not reach a potential from its neighbours, at raw cost + neutral, so
// that the gradient is defined right at the goal. Outer-ring cells are left alone.
void clearEndpoint(const CostGrid& costmap, const CellCosts& costs, bool quadratic, int goal_x,
                   int goal_y, int s, std::vector<float>& potential);

}  // namespace mrpb::nav
