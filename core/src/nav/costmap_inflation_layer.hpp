// costmap_2d's inflation layer: a wavefront from every lethal cell, in increasing distance
// order, in which each cell inherits the obstacle cell it was reached from and takes the cost
// C(d) of its distance d to that cell. This is costmap_2d's propagation itself (not a distance
// transform), so costs match it exactly, including where the inherited source is not the
// nearest obstacle.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <vector>

#include "costmap_window.hpp"
#include "mrpb/costmap.hpp"

namespace mrpb::costmap {

// C(d) for a distance d in cells: 254 at 0, 253 within the inscribed radius, then
// floor(252 exp(-k (d res - r_i))).
std::uint8_t inflationCost(double distance_cells, double resolution, double inscribed_radius,
                           double cost_scaling_factor);

class InflationLayer {
 public:
  InflationLayer(const CostmapDef& def, double inscribed_radius);

  // Grows the bounds by the inflation radius, joined with the previous update's bounds so that
  // costs around a cleared obstacle are recomputed. The first update covers the whole map.
  void updateBounds(WorldBounds& bounds);
  void updateCosts(CostGrid& master, const CellBox& box);

 private:
  struct Cell {
    int x, y;
    int src_x, src_y;
  };

  int tableIndex(int dx, int dy) const { return dx * table_size_ + dy; }
  CostmapDef def_;
  int cell_radius_;
  int table_size_;
  std::vector<std::uint8_t> cost_table_;  // by |dx|, |dy| from the source
  std::vector<int> bin_table_;            // distance bin by |dx|, |dy|; -1 beyond the radius
  std::vector<std::vector<Cell>> bins_;   // one per distinct distance, increasing
  // Per cell, relative to this update's base_: base_ once expanded, base_ + 1 + b while its
  // earliest entry is in bin b; anything below base_ is from earlier updates.
  std::vector<std::uint32_t> state_;
  std::uint32_t base_ = 0;
  bool first_update_ = true;
  WorldBounds last_bounds_;
};

}  // namespace mrpb::costmap
