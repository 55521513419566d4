#include "mrpb/surface_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "mrpb/error.hpp"
#include "mrpb/world.hpp"

namespace mrpb {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Buckets this wide hold a handful of merged rectangles each on the MRPB maps, and a ring search
// rarely looks past the second ring.
constexpr double kBucketSize = 0.5;  // m
// A box whose squared distance exceeds the best distance's square by this factor cannot be nearer.
constexpr double kSquareMargin = 1.0 + 1e-12;

template <class Box>
double pointBoxDistance(Vec2 p, const Box& b, Vec2& nearest) {
  nearest = {std::clamp(p.x, b.x0, b.x1), std::clamp(p.y, b.y0, b.y1)};
  return std::hypot(p.x - nearest.x, p.y - nearest.y);
}

double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double t =
      len2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// Liang-Barsky: whether the segment ab meets the closed box.
template <class Box>
bool segmentMeetsBox(Vec2 a, Vec2 b, const Box& box) {
  double t0 = 0.0, t1 = 1.0;
  const double d[2] = {b.x - a.x, b.y - a.y};
  const double lo[2] = {box.x0 - a.x, box.y0 - a.y};
  const double hi[2] = {box.x1 - a.x, box.y1 - a.y};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (lo[k] > 0.0 || hi[k] < 0.0) return false;
      continue;
    }
    double ta = lo[k] / d[k], tb = hi[k] / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// Two disjoint convex sets are closest at a vertex of one of them.
template <class Box>
double segmentBoxDistance(Vec2 a, Vec2 b, const Box& box) {
  if (segmentMeetsBox(a, b, box)) return 0.0;
  Vec2 unused;
  double d = std::min(pointBoxDistance(a, box, unused), pointBoxDistance(b, box, unused));
  for (const Vec2 corner :
       {Vec2{box.x0, box.y0}, Vec2{box.x1, box.y0}, Vec2{box.x0, box.y1}, Vec2{box.x1, box.y1}})
    d = std::min(d, pointSegmentDistance(corner, a, b));
  return d;
}

}  // namespace

SurfaceDistance::SurfaceDistance(const OccupancyGrid& truth)
    : SurfaceDistance(truth, mergeObstacleCells(truth)) {}

SurfaceDistance::SurfaceDistance(const OccupancyGrid& truth, const std::vector<CellRect>& obstacles)
    : resolution_(truth.info.resolution),
      origin_x_(truth.info.origin_x),
      origin_y_(truth.info.origin_y),
      width_(truth.info.width),
      height_(truth.info.height) {
  if (truth.data.size() != truth.info.size())
    throw Error("SurfaceDistance: grid data size is not width * height");
  occupied_.resize(truth.data.size());
  std::transform(truth.data.begin(), truth.data.end(), occupied_.begin(),
                 [](std::int8_t v) { return isObstacleCell(v) ? 1 : 0; });
  for (const CellRect& r : obstacles) {
    boxes_.push_back({origin_x_ + r.x * resolution_, origin_y_ + r.y * resolution_,
                      origin_x_ + (r.x + r.width) * resolution_,
                      origin_y_ + (r.y + r.height) * resolution_});
  }
  bucket_ = std::max(kBucketSize, resolution_);
  bucket_cols_ = std::max(1, static_cast<int>(std::ceil(width_ * resolution_ / bucket_)));
  bucket_rows_ = std::max(1, static_cast<int>(std::ceil(height_ * resolution_ / bucket_)));
  const auto range = [&](double lo, double hi, double origin, int count, int& first, int& last) {
    first = std::clamp(static_cast<int>(std::floor((lo - origin) / bucket_)), 0, count - 1);
    last = std::clamp(static_cast<int>(std::floor((hi - origin) / bucket_)), 0, count - 1);
  };
  std::vector<std::vector<std::uint32_t>> lists(static_cast<std::size_t>(bucket_cols_) *
                                                bucket_rows_);
  for (std::uint32_t k = 0; k < boxes_.size(); ++k) {
    int cx0, cx1, cy0, cy1;
    range(boxes_[k].x0, boxes_[k].x1, origin_x_, bucket_cols_, cx0, cx1);
    range(boxes_[k].y0, boxes_[k].y1, origin_y_, bucket_rows_, cy0, cy1);
    for (int cy = cy0; cy <= cy1; ++cy)
      for (int cx = cx0; cx <= cx1; ++cx)
        lists[static_cast<std::size_t>(cy) * bucket_cols_ + cx].push_back(k);
  }
  bucket_start_.push_back(0);
  for (const auto& l : lists) {
    bucket_boxes_.insert(bucket_boxes_.end(), l.begin(), l.end());
    bucket_start_.push_back(static_cast<std::uint32_t>(bucket_boxes_.size()));
  }
}

bool SurfaceDistance::obstacle(int x, int y) const {
  return x >= 0 && y >= 0 && x < width_ && y < height_ &&
         occupied_[static_cast<std::size_t>(y) * width_ + x] != 0;
}

double SurfaceDistance::distance(Vec2 p) const {
  Vec2 unused;
  return distance(p, unused);
}

// Rings of buckets around p's bucket, until no box of a farther ring can be closer than the
// best so far: a box beyond ring k is at least as far as the edge of the rings 0..k.
double SurfaceDistance::distance(Vec2 p, Vec2& nearest) const {
  nearest = p;
  if (boxes_.empty()) return kInf;
  const int bx =
      std::clamp(static_cast<int>(std::floor((p.x - origin_x_) / bucket_)), 0, bucket_cols_ - 1);
  const int by =
      std::clamp(static_cast<int>(std::floor((p.y - origin_y_) / bucket_)), 0, bucket_rows_ - 1);
  double best = kInf, best_sq = kInf;
  const int rings = std::max(bucket_cols_, bucket_rows_);
  for (int k = 0; k < rings; ++k) {
    for (int cy = std::max(0, by - k); cy <= std::min(bucket_rows_ - 1, by + k); ++cy) {
      const bool edge_row = cy == by - k || cy == by + k;
      for (int cx = std::max(0, bx - k); cx <= std::min(bucket_cols_ - 1, bx + k); ++cx) {
        if (!edge_row && cx != bx - k && cx != bx + k) continue;
        const std::size_t b = static_cast<std::size_t>(cy) * bucket_cols_ + cx;
        for (std::uint32_t i = bucket_start_[b]; i < bucket_start_[b + 1]; ++i) {
          const Box& box = boxes_[bucket_boxes_[i]];
          const Vec2 q{std::clamp(p.x, box.x0, box.x1), std::clamp(p.y, box.y0, box.y1)};
          const double dx = p.x - q.x, dy = p.y - q.y;
          // hypot only for a box that may beat the best: the squared sum can be off from
          // hypot's square by a few ulps, never by the margin.
          if (dx * dx + dy * dy > best_sq) continue;
          const double d = std::hypot(dx, dy);
          if (d < best) best = d, best_sq = d * d * kSquareMargin, nearest = q;
        }
      }
    }
    const double reach = std::min(
        {p.x - (origin_x_ + (bx - k) * bucket_), origin_x_ + (bx + k + 1) * bucket_ - p.x,
         p.y - (origin_y_ + (by - k) * bucket_), origin_y_ + (by + k + 1) * bucket_ - p.y});
    if (best <= reach) break;
  }
  return best;
}

template <class KeepBucket, class Visit>
void SurfaceDistance::forBoxesNear(Vec2 lo, Vec2 hi, KeepBucket keep, Visit visit) const {
  const auto cell = [&](double v, double origin, int count) {
    return std::clamp(static_cast<int>(std::floor((v - origin) / bucket_)), 0, count - 1);
  };
  for (int cy = cell(lo.y, origin_y_, bucket_rows_); cy <= cell(hi.y, origin_y_, bucket_rows_);
       ++cy) {
    for (int cx = cell(lo.x, origin_x_, bucket_cols_); cx <= cell(hi.x, origin_x_, bucket_cols_);
         ++cx) {
      const Box region{origin_x_ + cx * bucket_, origin_y_ + cy * bucket_,
                       origin_x_ + (cx + 1) * bucket_, origin_y_ + (cy + 1) * bucket_};
      if (!keep(region)) continue;
      const std::size_t b = static_cast<std::size_t>(cy) * bucket_cols_ + cx;
      for (std::uint32_t i = bucket_start_[b]; i < bucket_start_[b + 1]; ++i)
        if (!visit(boxes_[bucket_boxes_[i]])) return;
    }
  }
}

bool SurfaceDistance::segmentClear(Vec2 a, Vec2 b, double clearance) const {
  const Vec2 lo{std::min(a.x, b.x) - clearance, std::min(a.y, b.y) - clearance};
  const Vec2 hi{std::max(a.x, b.x) + clearance, std::max(a.y, b.y) + clearance};
  bool clear = true;
  // A bucket the segment passes far from holds only boxes at least as far.
  forBoxesNear(
      lo, hi, [&](const Box& region) { return segmentBoxDistance(a, b, region) < clearance; },
      [&](const Box& box) { return clear = segmentBoxDistance(a, b, box) >= clearance; });
  return clear;
}

bool SurfaceDistance::isConvexCorner(int i, int j) const {
  const bool sw = obstacle(i - 1, j - 1), se = obstacle(i, j - 1);
  const bool nw = obstacle(i - 1, j), ne = obstacle(i, j);
  const int count = sw + se + nw + ne;
  return count == 1 || (count == 2 && sw == ne);
}

// Every convex corner of the union is a corner of the merged box holding its obstacle cell (the
// cells beside it across the corner's two edges are free, so the box ends there).
std::vector<SurfaceDistance::Corner> SurfaceDistance::convexCornersNear(Vec2 a, Vec2 b,
                                                                        double reach) const {
  std::vector<std::pair<int, int>> found;
  const Vec2 lo{std::min(a.x, b.x) - reach, std::min(a.y, b.y) - reach};
  const Vec2 hi{std::max(a.x, b.x) + reach, std::max(a.y, b.y) + reach};
  forBoxesNear(
      lo, hi, [&](const Box& region) { return segmentBoxDistance(a, b, region) < reach; },
      [&](const Box& box) {
        for (const Vec2 c : {Vec2{box.x0, box.y0}, Vec2{box.x1, box.y0}, Vec2{box.x0, box.y1},
                             Vec2{box.x1, box.y1}}) {
          if (pointSegmentDistance(c, a, b) >= reach) continue;
          const int i = static_cast<int>(std::lround((c.x - origin_x_) / resolution_));
          const int j = static_cast<int>(std::lround((c.y - origin_y_) / resolution_));
          if (isConvexCorner(i, j)) found.emplace_back(i, j);
        }
        return true;
      });
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  std::vector<Corner> corners;
  for (const auto& [i, j] : found) corners.push_back(cornerAt(i, j));
  return corners;
}

SurfaceDistance::Corner SurfaceDistance::cornerAt(int i, int j) const {
  const double h = 0.5 * resolution_;
  Corner c{{origin_x_ + i * resolution_, origin_y_ + j * resolution_}, {0.0, 0.0}};
  for (const auto& [dx, dy] : {std::pair{-1, -1}, {0, -1}, {-1, 0}, {0, 0}}) {
    if (!obstacle(i + dx, j + dy)) continue;
    c.inward.x += dx < 0 ? -h : h;
    c.inward.y += dy < 0 ? -h : h;
  }
  return c;
}

// Follows the boundary from q, the obstacle on one side, vertex by vertex: straight on while the
// cells ahead are obstacle on that side and free on the other, turning away from the obstacle at
// a concave vertex (both obstacle), and stopping at a convex one (the obstacle side free).
bool SurfaceDistance::cornerAlongBoundary(Vec2 q, Vec2 dir, Corner& corner) const {
  const double fx = (q.x - origin_x_) / resolution_, fy = (q.y - origin_y_) / resolution_;
  const bool on_vertical = std::abs(fx - std::round(fx)) < 1e-6;
  const bool on_horizontal = std::abs(fy - std::round(fy)) < 1e-6;
  const bool along_x = on_horizontal && (!on_vertical || std::abs(dir.x) >= std::abs(dir.y));
  if (!along_x && !on_vertical) return false;
  int dx = along_x ? (dir.x > 0.0 ? 1 : -1) : 0, dy = along_x ? 0 : (dir.y > 0.0 ? 1 : -1);
  if ((along_x ? dir.x : dir.y) == 0.0) return false;
  // The first vertex ahead of q, and which side of the travel the obstacle is on.
  int vx = static_cast<int>(along_x ? (dx > 0 ? std::ceil(fx - 1e-9) : std::floor(fx + 1e-9))
                                    : std::lround(fx));
  int vy = static_cast<int>(along_x ? std::lround(fy)
                                    : (dy > 0 ? std::ceil(fy - 1e-9) : std::floor(fy + 1e-9)));
  // The cell beside the unit edge behind v, on side `side` (+1 left of the travel, -1 right).
  const auto cellBeside = [&](int x, int y, int ax, int ay, int side, double ahead) {
    const double cx = x + 0.5 * ax * ahead - 0.5 * side * ay;
    const double cy = y + 0.5 * ay * ahead + 0.5 * side * ax;
    return obstacle(static_cast<int>(std::floor(cx)), static_cast<int>(std::floor(cy)));
  };
  const int side = cellBeside(vx, vy, dx, dy, 1, -1.0) ? 1 : -1;
  if (!cellBeside(vx, vy, dx, dy, side, -1.0) || cellBeside(vx, vy, dx, dy, -side, -1.0))
    return false;  // q is not on a boundary edge along the travel
  for (int steps = 0; steps < 4 * (width_ + height_); ++steps) {
    if (!cellBeside(vx, vy, dx, dy, side, 1.0)) {  // the obstacle ends: a convex corner
      if (!isConvexCorner(vx, vy)) return false;
      corner = cornerAt(vx, vy);
      return true;
    }
    if (cellBeside(vx, vy, dx, dy, -side, 1.0)) {  // concave: turn toward the free side
      const int nx = side * dy, ny = -side * dx;
      dx = nx, dy = ny;
    }
    vx += dx, vy += dy;
  }
  return false;
}

Vec2 SurfaceDistance::cellCentre(int x, int y) const {
  return {origin_x_ + (x + 0.5) * resolution_, origin_y_ + (y + 0.5) * resolution_};
}

void SurfaceDistance::cellOf(Vec2 p, int& x, int& y) const {
  x = static_cast<int>(std::floor((p.x - origin_x_) / resolution_));
  y = static_cast<int>(std::floor((p.y - origin_y_) / resolution_));
}

}  // namespace mrpb
