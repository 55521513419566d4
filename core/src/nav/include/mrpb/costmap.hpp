// Layered costmaps with the semantics of ROS costmap_2d (noetic): a static layer from a prior
// map, an obstacle layer fed by laser scans (raytrace clearing, marking) and an inflation layer,
// merged into one master grid of costs 0 free .. 253 inscribed, 254 lethal, 255 unknown.
// Each update recomputes only the box of cells that can have changed (costmap_2d updateBounds).
// Inflation is costmap_2d's own wavefront (cells inherit their source obstacle), not a distance
// transform, so costs equal costmap_2d's, which may sit slightly below C(exact distance).
#pragma once

#include <memory>

#include "mrpb/geometry.hpp"
#include "mrpb/grid.hpp"
#include "mrpb/laser_scan.hpp"
#include "mrpb/planner.h"

namespace mrpb {

struct CostmapDef {
  // A rolling window is width x height metres centred on the robot, its cells anchored to a
  // world lattice of `resolution` through (0, 0). Otherwise the costmap covers the static
  // map's extent (width/height unused).
  bool rolling_window = false;
  double width = 5.5;               // m, rolling window only
  double height = 5.5;              // m, rolling window only
  double resolution = 0.05;         // m per cell; a static map of another resolution is resampled
                                    // at the costmap's cell centres
  bool track_unknown_space = true;  // unknown stays 255 (else it becomes free)
  bool trinary = true;              // static map values below lethal_threshold become free
  int lethal_threshold = 100;       // occupancy (0..100) at and above which a cell is lethal

  bool static_layer = true;
  bool obstacle_layer = true;
  bool inflation_layer = true;

  double obstacle_range = 3.0;     // m, returns closer than this are marked lethal
  double raytrace_range = 4.0;     // m, rays clear free space up to this length
  bool footprint_clearing = true;  // the robot's own footprint is cleared in the obstacle layer
  // How rays clear the cells the obstacle layer marked. kEveryCell is costmap_2d's: a ray clears
  // every cell it crosses, so rays grazing a wall erase its cells. kThroughHit keeps that where
  // the static map is known (the static layer holds those walls), but where it is unknown a
  // marked cell clears only when a ray passes within a quarter cell of the return that marked
  // it and goes on for at least through_hit_beyond: evidence that the point itself is free.
  // Walls learnt in unknown space then stay (docs/architecture.md). Fixed costmaps only.
  enum class Clearing { kEveryCell, kThroughHit };
  Clearing clearing = Clearing::kEveryCell;
  double through_hit_beyond = 0.5;  // m

  // Circular robot, approximated as costmap_2d does: a 16-gon of robot_radius, each vertex
  // pushed out by footprint_padding per axis. The inscribed radius is that polygon's.
  double robot_radius = MRPB_PAPER_ROBOT_RADIUS;  // m
  double footprint_padding = 0.01;                // m

  double inflation_radius = 0.5;      // m
  double cost_scaling_factor = 10.0;  // 1/m, exponential decay rate of inflated costs
  bool inflate_unknown = false;       // unknown cells also take inflated costs below 253

  // MRPB's local costmap: rolling 5.5 x 5.5 m at 0.05 m, static + obstacle, no inflation.
  static CostmapDef local();
  // MRPB's global costmap: static + obstacle + inflation over the whole prior map, cleared
  // through hits so that walls learnt in unknown space stay (docs/architecture.md).
  static CostmapDef global();
};

// A half-open box of cells [x0, x1) x [y0, y1) of the master grid.
struct CellBox {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;

  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool contains(int mx, int my) const { return mx >= x0 && mx < x1 && my >= y0 && my < y1; }
};

class LayeredCostmap {
 public:
  // static_map is copied as needed and not kept. It is required by the static layer and by a
  // costmap that is not a rolling window. Throws mrpb::Error on an invalid def or map.
  LayeredCostmap(const CostmapDef& def, const OccupancyGrid* static_map);
  ~LayeredCostmap();
  LayeredCostmap(LayeredCostmap&&) noexcept;
  LayeredCostmap& operator=(LayeredCostmap&&) noexcept;

  // Recentres a rolling window on the robot, clears and marks with the scan (may be null),
  // clears the footprint, and recomputes the changed box of the master grid.
  void update(const Pose2& robot, const LaserScan* scan);

  // move_base's costmap reset: the obstacle layer forgets what it marked outside the side x side
  // square around the robot, and the next update recomputes the whole grid.
  void clearObstaclesOutside(const Pose2& robot, double side);

  const CostGrid& grid() const { return master_; }
  double inscribedRadius() const { return inscribed_radius_; }
  // The cells the last update reset and recomputed (inflation may also raise cells around it).
  const CellBox& lastUpdateBox() const { return last_box_; }

 private:
  struct Layers;

  CostmapDef def_;
  CostGrid master_;
  double inscribed_radius_ = 0.0;
  CellBox last_box_;
  bool full_update_ = false;  // the next update covers every cell
  std::unique_ptr<Layers> layers_;
};

}  // namespace mrpb
