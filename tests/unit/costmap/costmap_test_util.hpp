// Hand-made maps and scans for the costmap tests.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "mrpb/costmap.hpp"
#include "mrpb/grid.hpp"
#include "mrpb/laser_scan.hpp"

namespace mrpb::testing {

inline constexpr float kNoReturn = std::numeric_limits<float>::infinity();

inline OccupancyGrid makeMap(int width, int height, double resolution, std::int8_t fill,
                             double origin_x = 0.0, double origin_y = 0.0) {
  GridInfo info;
  info.width = width;
  info.height = height;
  info.resolution = resolution;
  info.origin_x = origin_x;
  info.origin_y = origin_y;
  return OccupancyGrid(info, fill);
}

// Beams at the given angles (rad, relative to the sensor heading) with the given ranges.
// angle_increment 0 repeats one angle, which lets two beams share a ray.
inline LaserScan makeScan(const Pose2& origin, double angle_min, double angle_increment,
                          std::vector<float> ranges) {
  LaserScan scan;
  scan.origin = origin;
  scan.angle_min = angle_min;
  scan.angle_increment = angle_increment;
  scan.ranges = std::move(ranges);
  return scan;
}

inline LaserScan oneBeam(const Pose2& origin, double angle, float range) {
  return makeScan(origin, angle, 0.0, {range});
}

// C(d) as the spec writes it, d in cells: 0 beyond the inflation radius.
inline int specInflationCost(double d_cells, const CostmapDef& def, double inscribed) {
  if (d_cells == 0.0) return kCostLethal;
  if (d_cells > std::ceil(def.inflation_radius / def.resolution)) return 0;
  if (d_cells * def.resolution <= inscribed) return kCostInscribed;
  return static_cast<int>(std::floor(
      252.0 * std::exp(-def.cost_scaling_factor * (d_cells * def.resolution - inscribed))));
}

// costmap_2d's wavefront reaches a cell from an obstacle that may be a little farther than the
// nearest one, so its cost lies between C(d) and C(d + this), d the exact distance in cells.
inline constexpr double kWavefrontSlackCells = 0.5;

// The cell under a world point of the costmap's grid.
inline std::uint8_t costAt(const LayeredCostmap& costmap, double wx, double wy) {
  const GridInfo& info = costmap.grid().info;
  return costmap.grid().at(info.worldToMapX(wx), info.worldToMapY(wy));
}

}  // namespace mrpb::testing
