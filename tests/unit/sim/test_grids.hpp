// Synthetic ground-truth grids shared by the simulator tests.
#pragma once

#include <random>

#include "mrpb/grid.hpp"

namespace mrpb::testing {

inline OccupancyGrid freeGrid(int width, int height, double resolution, double origin_x,
                              double origin_y) {
  GridInfo info;
  info.width = width;
  info.height = height;
  info.resolution = resolution;
  info.origin_x = origin_x;
  info.origin_y = origin_y;
  return OccupancyGrid(info, kOccupancyFree);
}

// A closed room: the outermost ring of cells is occupied.
inline OccupancyGrid walledRoom(int width, int height, double resolution) {
  OccupancyGrid g = freeGrid(width, height, resolution, 0.0, 0.0);
  for (int x = 0; x < width; ++x) g.at(x, 0) = g.at(x, height - 1) = kOccupancyOccupied;
  for (int y = 0; y < height; ++y) g.at(0, y) = g.at(width - 1, y) = kOccupancyOccupied;
  return g;
}

// Cells occupied with probability `density`; a quarter of the rest unknown, some in between.
inline OccupancyGrid randomGrid(int width, int height, double resolution, double density,
                                unsigned seed) {
  OccupancyGrid g = freeGrid(width, height, resolution, -1.3, 2.7);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (auto& c : g.data) {
    const double p = u(rng);
    if (p < density) {
      c = kOccupancyOccupied;
    } else if (p < density + 0.25 * (1.0 - density)) {
      c = kOccupancyUnknown;
    } else if (p < density + 0.3 * (1.0 - density)) {
      c = 99;  // high cost but below the obstacle threshold: free for the simulator
    }
  }
  return g;
}

}  // namespace mrpb::testing
