#include "mrpb/obstacle_cells.hpp"

#include <algorithm>
#include <cstddef>

namespace mrpb {

std::vector<CellRect> mergeObstacleCells(const OccupancyGrid& grid) {
  const GridInfo& g = grid.info;
  std::vector<std::uint8_t> covered(g.size(), 0);
  const auto free = [&](int x, int y) {
    const std::size_t i = g.index(x, y);
    return !isObstacleCell(grid.data[i]) || covered[i] != 0;
  };
  std::vector<CellRect> rects;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      if (free(x, y)) continue;
      CellRect r{x, y, 1, 1};
      while (r.x + r.width < g.width && !free(r.x + r.width, y)) ++r.width;
      const auto rowFits = [&](int row) {
        for (int cx = r.x; cx < r.x + r.width; ++cx) {
          if (free(cx, row)) return false;
        }
        return true;
      };
      while (r.y + r.height < g.height && rowFits(r.y + r.height)) ++r.height;
      for (int cy = r.y; cy < r.y + r.height; ++cy) {
        std::fill_n(covered.begin() + static_cast<std::ptrdiff_t>(g.index(r.x, cy)), r.width, 1);
      }
      rects.push_back(r);
    }
  }
  return rects;
}

}  // namespace mrpb
