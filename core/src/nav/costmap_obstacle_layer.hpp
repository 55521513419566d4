// costmap_2d's obstacle layer for one laser: a persistent grid that scans clear by raytracing
// and mark at their returns, merged into the master grid with max (updateWithMax).
#pragma once

#include <vector>

#include "costmap_footprint.hpp"
#include "costmap_window.hpp"
#include "mrpb/costmap.hpp"
#include "mrpb/laser_scan.hpp"

namespace mrpb::costmap {

class ObstacleLayer {
 public:
  // The layer grid takes the master grid's geometry; unknown cells hold the default value.
  ObstacleLayer(const CostmapDef& def, const GridInfo& master_info, Polygon footprint);

  void updateBounds(const Pose2& robot, const LaserScan* scan, WorldBounds& bounds);
  void updateCosts(CostGrid& master, const CellBox& box);

 private:
  // The scan's returns in the world frame, as laser_geometry projects them; inf (no return)
  // becomes a point just inside range_max so that it only clears (inf_is_valid).
  void projectScan(const LaserScan& scan);
  void raytraceFreespace(const Vec2& origin, WorldBounds& bounds);
  void markReturns(const Vec2& origin, WorldBounds& bounds);

  CostmapDef def_;
  CostGrid grid_;
  std::uint8_t default_value_;
  Polygon footprint_;
  Polygon placed_footprint_;
  std::vector<Vec2> points_;
  std::vector<double> beam_cos_;
  std::vector<double> beam_sin_;
  double beam_angle_min_ = 0.0;
  double beam_angle_increment_ = 0.0;
};

}  // namespace mrpb::costmap
