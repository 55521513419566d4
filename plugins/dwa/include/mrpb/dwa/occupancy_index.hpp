// Counts the non-free cells of any cell rectangle in O(1) (a summed-area table), so that the
// obstacle critic can skip poses whose whole footprint box is free: their cost is exactly 0.
#pragma once

#include <cstdint>
#include <vector>

#include "mrpb/plugin/costmap_view.hpp"

namespace mrpb::dwa {

class OccupancyIndex {
 public:
  void build(const mrpb::plugin::CostmapView& map);
  // Cells of cost != 0 in [x0, x1] x [y0, y1], which must lie on the map.
  std::int32_t nonFree(int x0, int y0, int x1, int y1) const {
    const int w = width_ + 1;
    return sums_[(y1 + 1) * w + x1 + 1] - sums_[y0 * w + x1 + 1] - sums_[(y1 + 1) * w + x0] +
           sums_[y0 * w + x0];
  }

 private:
  int width_ = 0;
  std::vector<std::int32_t> sums_;  // (width+1) x (height+1), first row and column 0
};

}  // namespace mrpb::dwa
