// A 2-D grid in the map frame: row-major, cell (0, 0) at the origin corner, x along columns.
// The same layout as ROS nav_msgs/OccupancyGrid and costmap_2d.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mrpb {

struct GridInfo {
  int width = 0;             // cells along x
  int height = 0;            // cells along y
  double resolution = 0.05;  // m per cell
  double origin_x = 0.0;     // world position of the corner of cell (0, 0)
  double origin_y = 0.0;

  bool contains(int mx, int my) const { return mx >= 0 && my >= 0 && mx < width && my < height; }
  std::size_t index(int mx, int my) const {
    return static_cast<std::size_t>(my) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(mx);
  }
  std::size_t size() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
  // floor((w - o) / res), as costmap_2d's worldToMap (callers check contains()).
  int worldToMapX(double wx) const {
    return static_cast<int>(std::floor((wx - origin_x) / resolution));
  }
  int worldToMapY(double wy) const {
    return static_cast<int>(std::floor((wy - origin_y) / resolution));
  }
  // Centre of a cell.
  double mapToWorldX(int mx) const { return origin_x + (mx + 0.5) * resolution; }
  double mapToWorldY(int my) const { return origin_y + (my + 0.5) * resolution; }
  double sizeX() const { return width * resolution; }
  double sizeY() const { return height * resolution; }
};

template <class T, class Allocator = std::allocator<T>>
struct Grid {
  GridInfo info;
  std::vector<T, Allocator> data;

  Grid() = default;
  Grid(const GridInfo& i, T fill) : info(i), data(i.size(), fill) {}

  T& at(int mx, int my) { return data[info.index(mx, my)]; }
  const T& at(int mx, int my) const { return data[info.index(mx, my)]; }
};

// Occupancy as in nav_msgs/OccupancyGrid: -1 unknown, 0 free .. 100 occupied.
using OccupancyGrid = Grid<std::int8_t>;
inline constexpr std::int8_t kOccupancyUnknown = -1;
inline constexpr std::int8_t kOccupancyFree = 0;
inline constexpr std::int8_t kOccupancyOccupied = 100;

// Costmap values as in costmap_2d.
using CostGrid = Grid<std::uint8_t>;
inline constexpr std::uint8_t kCostFree = 0;
inline constexpr std::uint8_t kCostInscribed = 253;
inline constexpr std::uint8_t kCostLethal = 254;
inline constexpr std::uint8_t kCostUnknown = 255;

}  // namespace mrpb
