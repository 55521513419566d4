// The robot footprint's cost on a costmap as base_local_planner's CostmapModel lays it down
// (polygon edges rasterised, interior unseen); the footprint itself is costmap_2d's 16-gon
// (mrpb/plugin/footprint.hpp).
#pragma once

#include <cmath>
#include <span>
#include <vector>

#include "mrpb/plugin/costmap_view.hpp"
#include "mrpb/plugin/footprint.hpp"

namespace mrpb::dwa {

struct Point2 {
  double x, y;
};

// Cell values as CostmapModel::pointCost: 255 -> -2, 254 -> -1, else the cost.
double pointCost(const mrpb::plugin::CostmapView& map, int mx, int my);

// The largest pointCost on the Bresenham line between two cells, or the first negative one.
double lineCost(const mrpb::plugin::CostmapView& map, int x0, int y0, int x1, int y1);

// CostmapModel::footprintCost of the robot-frame polygon `footprint`, scaled by `scale` about
// the centre and placed at (x, y) with yaw cosine `ct` and sine `st`: the maximum over its
// edges, or -1 when the centre or a vertex is off the map or an edge touches a lethal or unknown
// cell. With fewer than 3 points, only the centre cell counts, and 253 also fails.
double footprintCost(const mrpb::plugin::CostmapView& map, double x, double y, double ct, double st,
                     double scale, std::span<const Point2> footprint);
inline double footprintCost(const mrpb::plugin::CostmapView& map, const mrpb_pose2& p, double scale,
                            std::span<const Point2> footprint) {
  return footprintCost(map, p.x, p.y, std::cos(p.theta), std::sin(p.theta), scale, footprint);
}

}  // namespace mrpb::dwa
