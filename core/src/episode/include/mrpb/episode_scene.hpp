// What every episode on one truth map derives from it before its first step and never changes.
#pragma once

#include <memory>
#include <vector>

#include "mrpb/distance_field.hpp"
#include "mrpb/grid.hpp"
#include "mrpb/laser.hpp"
#include "mrpb/obstacle_cells.hpp"
#include "mrpb/surface_distance.hpp"

namespace mrpb {

// One truth map with what episodes derive from it: its obstacle cells merged (Box2D's static
// geometry), MRPB's distance field (d_mrpb), the exact obstacle surface (d, the reference path)
// and the laser's free-square tables. Immutable once built, so any number of episodes may
// read one at once; a suite builds it once per scenario in its parent, and the workers it forks
// find it computed and paged in instead of each building its own.
class EpisodeScene {
 public:
  // Throws mrpb::Error as DistanceField and SurfaceDistance do on a malformed grid.
  explicit EpisodeScene(const OccupancyGrid& truth);

  // Whether `truth` is the map this scene was built from (same geometry and cells).
  bool builtFrom(const OccupancyGrid& truth) const;

  const OccupancyGrid& truth() const { return truth_; }
  const std::shared_ptr<const std::vector<CellRect>>& obstacles() const { return obstacles_; }
  const DistanceField& field() const { return field_; }
  const SurfaceDistance& surface() const { return surface_; }
  const std::shared_ptr<const LaserGrid>& laserGrid() const { return laser_grid_; }

 private:
  OccupancyGrid truth_;
  std::shared_ptr<const std::vector<CellRect>> obstacles_;  // mergeObstacleCells(truth_)
  DistanceField field_;
  SurfaceDistance surface_;
  std::shared_ptr<const LaserGrid> laser_grid_;
};

}  // namespace mrpb
