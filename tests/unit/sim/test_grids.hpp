// Synthetic ground-truth grids shared by the simulator tests.
#pragma once

#include <random>

#include "mrpb/grid.hpp"
#include "synthetic_grids.hpp"

namespace mrpb::testing {

// A closed room: the outermost ring of cells is occupied.
inline OccupancyGrid walledRoom(int width, int height, double resolution) {
  OccupancyGrid g = makeMap(width, height, resolution, kOccupancyFree);
  for (int x = 0; x < width; ++x) g.at(x, 0) = g.at(x, height - 1) = kOccupancyOccupied;
  for (int y = 0; y < height; ++y) g.at(0, y) = g.at(width - 1, y) = kOccupancyOccupied;
  return g;
}

// Cells occupied with probability `density`; a quarter of the rest unknown, some in between.
inline OccupancyGrid randomGrid(int width, int height, double resolution, double density,
                                unsigned seed) {
  OccupancyGrid g = makeMap(width, height, resolution, kOccupancyFree, -1.3, 2.7);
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
