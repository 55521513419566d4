// Exact Euclidean distance to the obstacle surface of a ground-truth grid: the union of its
// obstacle cells' squares, which is the geometry World hands Box2D (mergeObstacleCells). The
// clearance d_i of the metrics and the reference path both measure against it, so "d below the
// robot's radius" and "Box2D reports a contact" describe the same event.
#pragma once

#include <cstdint>
#include <vector>

#include "mrpb/geometry.hpp"
#include "mrpb/grid.hpp"
#include "mrpb/obstacle_cells.hpp"

namespace mrpb {

class SurfaceDistance {
 public:
  // Copies what it needs of `truth` (obstacle: isObstacleCell). Throws mrpb::Error on a grid
  // whose data size is not width * height.
  explicit SurfaceDistance(const OccupancyGrid& truth);
  // The same, given the truth's obstacle cells as mergeObstacleCells(truth) gives them.
  SurfaceDistance(const OccupancyGrid& truth, const std::vector<CellRect>& obstacles);

  // Distance from p to the nearest obstacle square; 0 inside one, +infinity without obstacles.
  double distance(Vec2 p) const;
  // As distance(), and the nearest surface point in `nearest` (p itself when inside).
  double distance(Vec2 p, Vec2& nearest) const;
  // Whether every point of the segment ab keeps a distance >= clearance from the surface.
  bool segmentClear(Vec2 a, Vec2 b, double clearance) const;

  // A convex corner of the obstacle union: a grid vertex of which exactly one incident cell is an
  // obstacle (`inward` points from the vertex to that cell's centre), or exactly two diagonal
  // ones (`inward` is zero: the obstacle lies on two opposite sides).
  struct Corner {
    Vec2 at;
    Vec2 inward;
  };
  // The convex corners within `reach` of the segment ab, each once.
  std::vector<Corner> convexCornersNear(Vec2 a, Vec2 b, double reach) const;

  // From q on an edge of the obstacle union, the first convex corner met following the boundary
  // (the obstacle kept on the same side) in the direction `dir` projects on that edge.
  bool cornerAlongBoundary(Vec2 q, Vec2 dir, Corner& corner) const;

  // The grid: cell (x, y) covers origin + [x, x + 1) * resolution (and the same in y).
  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  Vec2 cellCentre(int x, int y) const;
  // The cell containing p (possibly outside 0..width-1, 0..height-1).
  void cellOf(Vec2 p, int& x, int& y) const;

 private:
  struct Box {
    double x0, y0, x1, y1;
  };
  // Visits the boxes listed in the buckets over [lo, hi] that `keep` accepts (by the bucket's
  // region), until `visit` returns false.
  template <class KeepBucket, class Visit>
  void forBoxesNear(Vec2 lo, Vec2 hi, KeepBucket keep, Visit visit) const;
  bool obstacle(int x, int y) const;
  bool isConvexCorner(int i, int j) const;
  Corner cornerAt(int i, int j) const;

  double resolution_ = 0.0;
  double origin_x_ = 0.0, origin_y_ = 0.0;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> occupied_;
  std::vector<Box> boxes_;
  // Buckets of bucket_ m over the grid; each lists the boxes that overlap it.
  double bucket_ = 0.0;
  int bucket_cols_ = 0, bucket_rows_ = 0;
  std::vector<std::uint32_t> bucket_start_;  // CSR: boxes of bucket b at [start[b], start[b+1])
  std::vector<std::uint32_t> bucket_boxes_;
};

}  // namespace mrpb
