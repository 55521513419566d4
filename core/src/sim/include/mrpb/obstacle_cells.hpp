// The ground truth's obstacle cells, and the rectangles they merge into: the static geometry
// World hands Box2D and SurfaceDistance measures against.
#pragma once

#include <cstdint>
#include <vector>

#include "mrpb/grid.hpp"

namespace mrpb {

// A cell of the ground truth is an obstacle when its occupancy is >= 100; unknown (-1) is free.
inline bool isObstacleCell(std::int8_t occupancy) { return occupancy >= kOccupancyOccupied; }

// A block of cells [x, x + width) x [y, y + height) in map (cell) coordinates.
struct CellRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

// Partitions the obstacle cells into disjoint axis-aligned rectangles, greedily: in row-major
// order each obstacle cell not yet covered starts a rectangle grown first along x, then along y
// while every cell of the next row is an uncovered obstacle.
std::vector<CellRect> mergeObstacleCells(const OccupancyGrid& grid);

}  // namespace mrpb
