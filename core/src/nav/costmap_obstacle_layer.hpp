// costmap_2d's obstacle layer for one laser: a persistent grid that scans clear by raytracing
// and mark at their returns, merged into the master grid with max (updateWithMax). Cells given
// to rememberHitsIn keep the return that marked them and clear only through it (kThroughHit).
#pragma once

#include <memory>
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

  // The cells (1 per master cell) whose marks clear only through their return.
  void rememberHitsIn(std::vector<std::uint8_t> cells);

  void updateBounds(const Pose2& robot, const LaserScan* scan, WorldBounds& bounds);
  // clear_costmap_recovery's clearMap: every cell outside the side x side square around the
  // robot back to the default value (what the laser marked there is forgotten).
  void clearOutside(const Pose2& robot, double side);
  void updateCosts(CostGrid& master, const CellBox& box);

 private:
  // The scan's returns in the world frame, as laser_geometry projects them; inf (no return)
  // becomes a point just inside range_max so that it only clears (inf_is_valid).
  void projectScan(const LaserScan& scan);
  void raytraceFreespace(Vec2 origin, WorldBounds& grown);
  // Whether the ray origin -> end shows the marked cell's return point to be free.
  bool seesThroughHit(int index, const Vec2& origin, const Vec2& end) const;
  void markReturns(Vec2 origin, WorldBounds& grown);
  // remembers_'s cells, or null where no cell is remembered (a layer given none).
  const std::uint8_t* remembered() const {
    return remembers_.empty() ? nullptr : remembers_.data();
  }

  CostmapDef def_;
  CostGrid grid_;
  std::uint8_t default_value_;
  Polygon footprint_;
  Polygon placed_footprint_;
  std::vector<Vec2> points_;
  std::vector<std::uint8_t> remembers_;  // cells cleared only through their hit
  // The return that last marked each such cell; read only where the layer holds a mark, so
  // left uninitialised (Vec2 would zero-fill the whole map). Allocated at the first such mark:
  // most episodes make none, and even an untouched array has the kernel zero the 2 MB page
  // its allocation writes a header to.
  struct Hit {
    double x, y;
  };
  std::unique_ptr<Hit[]> hits_;
  std::vector<double> beam_cos_;
  std::vector<double> beam_sin_;
  double beam_angle_min_ = 0.0;
  double beam_angle_increment_ = 0.0;
};

}  // namespace mrpb::costmap
