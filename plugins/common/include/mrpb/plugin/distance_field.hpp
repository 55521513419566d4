// Euclidean distance from every local-costmap cell to the nearest obstacle cell, for the
// clearance checks of the planners (OMPL, MPPI) (Felzenszwalb & Huttenlocher, ToC 8(19), 2012).
#pragma once

#include <cstdint>
#include <vector>

#include "mrpb/planner.h"

namespace mrpb::plugin {

// Which costmap cells count as obstacles.
struct ObstacleRuleDef {
  int lethal_threshold = MRPB_COST_LETHAL;  // cells >= this (and != unknown) are obstacles
  bool unknown_is_obstacle = true;          // whether MRPB_COST_UNKNOWN cells are obstacles
};

class DistanceField {
 public:
  // Recomputes the field for a costmap view (copied; the view may die afterwards).
  void build(const mrpb_costmap_view& view, const ObstacleRuleDef& rule);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  double originX() const { return origin_x_; }
  double originY() const { return origin_y_; }
  bool containsPoint(double wx, double wy) const;

  // Distance in m between the centre of cell (mx, my) and the nearest obstacle cell centre;
  // about 1e10 cells when the map holds no obstacle.
  double cellDistance(int mx, int my) const {
    return distance_[static_cast<std::size_t>(my) * width_ + mx];
  }
  // The distance from a world point to the nearest obstacle cell's square, m (0 off the map),
  // from the centre distances: interpolated, less half a cell diagonal, so that it overstates the
  // true distance by at most a fifth of a cell. The centre distance alone overstated it by up to
  // half a diagonal, 7 cm on 0.1 m cells, which let the robot touch walls.
  double clearance(double wx, double wy) const;

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 1.0;
  double origin_x_ = 0.0;
  double origin_y_ = 0.0;
  std::vector<double> distance_;
};

}  // namespace mrpb::plugin
