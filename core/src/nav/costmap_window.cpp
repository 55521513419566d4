#include "costmap_window.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

namespace mrpb::costmap {
namespace {

// Clamps one coordinate into the grid, without arithmetic on values far out of range.
int enforceBounds(double w, double origin, double resolution, int size) {
  if (w < origin) return 0;
  if (w >= resolution * size + origin) return size - 1;
  return static_cast<int>((w - origin) / resolution);
}

}  // namespace

CellBox boundsToCells(const GridInfo& info, const WorldBounds& bounds) {
  CellBox box;
  box.x0 = std::max(0, enforceBounds(bounds.min_x, info.origin_x, info.resolution, info.width));
  box.y0 = std::max(0, enforceBounds(bounds.min_y, info.origin_y, info.resolution, info.height));
  box.x1 = std::min(info.width,
                    enforceBounds(bounds.max_x, info.origin_x, info.resolution, info.width) + 1);
  box.y1 = std::min(info.height,
                    enforceBounds(bounds.max_y, info.origin_y, info.resolution, info.height) + 1);
  return box;
}

void scrollTo(CostGrid& grid, double new_origin_x, double new_origin_y, std::uint8_t fill) {
  GridInfo& info = grid.info;
  const int cell_ox = static_cast<int>((new_origin_x - info.origin_x) / info.resolution);
  const int cell_oy = static_cast<int>((new_origin_y - info.origin_y) / info.resolution);
  if (cell_ox == 0 && cell_oy == 0) return;

  // The overlap of the old and new windows, in old cells.
  const int x0 = std::clamp(cell_ox, 0, info.width);
  const int y0 = std::clamp(cell_oy, 0, info.height);
  const int x1 = std::clamp(cell_ox + info.width, 0, info.width);
  const int y1 = std::clamp(cell_oy + info.height, 0, info.height);

  std::vector<std::uint8_t> moved(info.size(), fill);
  for (int y = y0; x0 < x1 && y < y1; ++y) {
    std::memcpy(&moved[info.index(x0 - cell_ox, y - cell_oy)], &grid.data[info.index(x0, y)],
                static_cast<std::size_t>(x1 - x0));
  }
  grid.data.swap(moved);
  info.origin_x += cell_ox * info.resolution;
  info.origin_y += cell_oy * info.resolution;
}

void fillBox(CostGrid& grid, const CellBox& box, std::uint8_t value) {
  if (box.empty()) return;
  for (int y = box.y0; y < box.y1; ++y) {
    std::memset(&grid.data[grid.info.index(box.x0, y)], value,
                static_cast<std::size_t>(box.x1 - box.x0));
  }
}

}  // namespace mrpb::costmap
