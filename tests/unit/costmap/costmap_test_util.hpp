// Hand-made maps and scans for the costmap tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "mrpb/costmap.hpp"
#include "mrpb/grid.hpp"
#include "mrpb/laser_scan.hpp"
#include "synthetic_grids.hpp"

namespace mrpb::testing {

inline constexpr float kNoReturn = std::numeric_limits<float>::infinity();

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

// Brute-force inflation of a grid of merged layer costs, from the spec's C(d), with every
// obstacle taken slack cells farther than it is.
inline CostGrid bruteForceInflation(const CostGrid& merged, const CostmapDef& def, double inscribed,
                                    double slack) {
  const int rc = static_cast<int>(std::ceil(def.inflation_radius / def.resolution));
  CostGrid out = merged;
  const GridInfo& info = merged.info;
  for (int y = 0; y < info.height; ++y) {
    for (int x = 0; x < info.width; ++x) {
      double best = std::numeric_limits<double>::infinity();
      for (int oy = std::max(0, y - rc); oy <= std::min(info.height - 1, y + rc); ++oy) {
        for (int ox = std::max(0, x - rc); ox <= std::min(info.width - 1, x + rc); ++ox) {
          if (merged.at(ox, oy) == kCostLethal) best = std::min(best, std::hypot(x - ox, y - oy));
        }
      }
      if (best > rc) continue;
      const int c = specInflationCost(best == 0.0 ? 0.0 : best + slack, def, inscribed);
      std::uint8_t& cell = out.at(x, y);
      if (cell != kCostUnknown) {
        cell = std::max<std::uint8_t>(cell, static_cast<std::uint8_t>(c));
      } else if (c >= kCostInscribed) {  // unknown takes only inscribed and lethal costs
        cell = static_cast<std::uint8_t>(c);
      }
    }
  }
  return out;
}

// Whether a wavefront cost lies between the brute-force costs of the exact and the farther
// distances. Unknown breaks the order: a cell stays 255 when its cost is below 253.
inline bool withinWavefrontSlack(int got, int exact, int farther) {
  if (exact == kCostUnknown) return got == kCostUnknown;
  if (farther == kCostUnknown)
    return got == kCostUnknown || (got >= kCostInscribed && got <= exact);
  return got >= farther && got <= exact;
}

// The cell under a world point of the costmap's grid.
inline std::uint8_t costAt(const LayeredCostmap& costmap, double wx, double wy) {
  const GridInfo& info = costmap.grid().info;
  return costmap.grid().at(info.worldToMapX(wx), info.worldToMapY(wy));
}

}  // namespace mrpb::testing
