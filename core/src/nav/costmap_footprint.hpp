// The robot footprint placed and filled into a grid as costmap_2d does it; the footprint of a
// radius is mrpb/plugin/footprint.hpp, the planners' one.
#pragma once

#include <cstdint>
#include <vector>

#include "mrpb/geometry.hpp"
#include "mrpb/grid.hpp"

namespace mrpb::costmap {

using Polygon = std::vector<Vec2>;

// The smallest distance from the polygon's origin to a vertex or an edge
// (costmap_2d's calculateMinAndMaxDistances).
double inscribedRadius(const Polygon& footprint);

// The footprint placed at a pose in the world frame.
Polygon placeFootprint(const Polygon& footprint, const Pose2& pose);

// costmap_2d's setConvexPolygonCost: writes value into the cells of the polygon's outline and
// every column between them. Does nothing when a vertex lies outside the grid.
void fillConvexPolygon(Grid<std::uint8_t>& grid, const Polygon& world_polygon, std::uint8_t value);

}  // namespace mrpb::costmap
