// costmap_2d's static layer: the prior occupancy map turned into costs once, then written over
// the master grid (overwrite, unknown included) wherever a master cell centre falls on it.
#pragma once

#include "costmap_window.hpp"
#include "mrpb/costmap.hpp"
#include "mrpb/grid.hpp"

namespace mrpb::costmap {

class StaticLayer {
 public:
  StaticLayer(const CostmapDef& def, const OccupancyGrid& map);

  // A rolling window rewrites the whole map every update; a fixed costmap only once.
  void updateBounds(bool rolling, WorldBounds& bounds);
  void updateCosts(CostGrid& master, const CellBox& box) const;

 private:
  CostGrid costs_;
  bool first_update_ = true;
};

}  // namespace mrpb::costmap
