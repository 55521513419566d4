// Building synthetic grids in tests: the geometry of a grid, and an occupancy map of one value.
#pragma once

#include <cstdint>

#include "mrpb/grid.hpp"

namespace mrpb::testing {

// width x height cells of `resolution` m, cell (0, 0)'s corner at (origin_x, origin_y) m.
inline GridInfo gridInfo(int width, int height, double resolution, double origin_x = 0.0,
                         double origin_y = 0.0) {
  GridInfo info;
  info.width = width;
  info.height = height;
  info.resolution = resolution;
  info.origin_x = origin_x;
  info.origin_y = origin_y;
  return info;
}

inline OccupancyGrid makeMap(int width, int height, double resolution, std::int8_t fill,
                             double origin_x = 0.0, double origin_y = 0.0) {
  return OccupancyGrid(gridInfo(width, height, resolution, origin_x, origin_y), fill);
}

}  // namespace mrpb::testing
