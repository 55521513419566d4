// Update-box arithmetic and the rolling-window scroll shared by the master grid and the layers.
#pragma once

#include <cstdint>

#include "mrpb/costmap.hpp"
#include "mrpb/grid.hpp"

namespace mrpb::costmap {

// World-frame box that the layers grow during updateBounds; starts empty.
struct WorldBounds {
  double min_x = 1e30;
  double min_y = 1e30;
  double max_x = -1e30;
  double max_y = -1e30;

  void touch(double x, double y) {
    if (x < min_x) min_x = x;
    if (y < min_y) min_y = y;
    if (x > max_x) max_x = x;
    if (y > max_y) max_y = y;
  }
};

// costmap_2d's worldToMap: false outside the grid; truncation equals floor inside it.
inline bool worldToMap(const GridInfo& info, double wx, double wy, int& mx, int& my) {
  if (wx < info.origin_x || wy < info.origin_y) return false;
  mx = static_cast<int>((wx - info.origin_x) / info.resolution);
  my = static_cast<int>((wy - info.origin_y) / info.resolution);
  return mx < info.width && my < info.height;
}

// The cells of the grid that the world bounds cover, as costmap_2d's updateMap clamps them
// (worldToMapEnforceBounds, then one past the maximum cell).
CellBox boundsToCells(const GridInfo& info, const WorldBounds& bounds);

// costmap_2d's getSizeInMetersX/Y: (n - 0.5) cells. The rolling window is centred with it.
inline double rollingSizeX(const GridInfo& info) { return (info.width - 0.5) * info.resolution; }
inline double rollingSizeY(const GridInfo& info) { return (info.height - 0.5) * info.resolution; }

// costmap_2d's updateOrigin: moves the grid by a whole number of cells towards the new origin
// (truncated towards zero), keeps the overlapping cells world-anchored and fills the rest.
void scrollTo(CostGrid& grid, double new_origin_x, double new_origin_y, std::uint8_t fill);

// Sets the cells of the box to value.
void fillBox(CostGrid& grid, const CellBox& box, std::uint8_t value);

}  // namespace mrpb::costmap
