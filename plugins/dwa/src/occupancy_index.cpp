#include "mrpb/dwa/occupancy_index.hpp"

namespace mrpb::dwa {

void OccupancyIndex::build(const mrpb::plugin::CostmapView& map) {
  width_ = map.width();
  const int w = width_ + 1;
  sums_.assign(static_cast<std::size_t>(w) * (map.height() + 1), 0);
  for (int my = 0; my < map.height(); ++my) {
    std::int32_t row = 0;
    for (int mx = 0; mx < width_; ++mx) {
      row += map.cost(mx, my) != MRPB_COST_FREE;
      sums_[(my + 1) * w + mx + 1] = sums_[my * w + mx + 1] + row;
    }
  }
}

}  // namespace mrpb::dwa
