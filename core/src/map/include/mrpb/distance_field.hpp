// Distance to the nearest obstacle: the exact Euclidean distance transform of Felzenszwalb and
// Huttenlocher ("Distance Transforms of Sampled Functions", Theory of Computing 8(19), 2012), and
// a field of metric clearance over an occupancy grid with bicubic interpolation between cell
// centres, as the MRPB paper computes d_i.
#pragma once

#include <cstdint>
#include <memory>

#include "mrpb/grid.hpp"
#include "mrpb/huge_page_allocator.hpp"

namespace mrpb {

// Squared distance, in cells^2, from each cell centre to the nearest obstacle cell centre
// (obstacle: a non-zero cell of `obstacles`); +infinity everywhere when there is no obstacle.
// Exact: the results are integers held exactly in doubles. O(width * height).
template <class Allocator = std::allocator<double>>
Grid<double, Allocator> squaredDistanceTransform(const Grid<std::uint8_t>& obstacles);

// Metric clearance over a map: obstacle cells are those with occupancy >= 100; unknown (-1) counts
// as free, because in MRPB's ground-truth maps unknown is empty floor the map's wavefront did not
// reach (see the MRPB data README).
class DistanceField {
 public:
  explicit DistanceField(const OccupancyGrid& map);

  const GridInfo& info() const { return distance_.info; }

  // Distance (m) from the centre of cell (mx, my) to the nearest obstacle cell centre; the cell
  // must be on the map. +infinity when the map has no obstacle.
  double cellDistance(int mx, int my) const { return distance_.at(mx, my); }

  // Distance (m) at a world point: bicubic (Catmull-Rom, Keys a = -0.5) interpolation of the cell
  // centre distances, which reproduces them exactly at cell centres and is C1 in between; near
  // the border the 4 x 4 stencil extends the grid linearly; results are clamped at 0.
  // Off the map, the distance at the nearest point q of the map plus |p - q|: continuous across
  // the border and an upper bound on the true distance. +infinity when the map has no obstacle.
  double distance(double wx, double wy) const;

  bool hasObstacle() const { return has_obstacle_; }

 private:
  double sample(int mx, int my) const;
  double interpolate(double wx, double wy) const;

  // Metres, at cell centres. Built once per truth map and read by every worker a suite forks.
  Grid<double, HugePageAllocator<double>> distance_;
  bool has_obstacle_ = false;
};

}  // namespace mrpb
