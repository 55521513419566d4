#include "costmap_obstacle_layer.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "costmap_raytrace.hpp"

namespace mrpb::costmap {
namespace {

// laser_geometry keeps returns in [range_min, range_max); the obstacle layer's inf_is_valid
// callback first turns +inf into range_max minus this (a tenth of a millimetre).
constexpr double kInfEpsilon = 1e-4;
// raytraceFreespace pulls an end point clipped at the far map edge back inside by this.
constexpr double kFarEdgeInset = 0.001;

// costmap_2d's cellDistance.
int cellDistance(double world_dist, double resolution) {
  return static_cast<int>(std::max(0.0, std::ceil(world_dist / resolution)));
}

// Clips the ray origin -> end to the map rectangle, in the order and with the arithmetic of
// costmap_2d's raytraceFreespace (the far edges are exclusive).
Vec2 clipToMap(const Vec2& o, Vec2 w, const GridInfo& info) {
  const double a = w.x - o.x;
  const double b = w.y - o.y;
  const double end_x = info.origin_x + info.width * info.resolution;
  const double end_y = info.origin_y + info.height * info.resolution;
  if (w.x < info.origin_x) w = {info.origin_x, o.y + b * ((info.origin_x - o.x) / a)};
  if (w.y < info.origin_y) w = {o.x + a * ((info.origin_y - o.y) / b), info.origin_y};
  if (w.x > end_x) w = {end_x - kFarEdgeInset, o.y + b * ((end_x - o.x) / a)};
  if (w.y > end_y) w = {o.x + a * ((end_y - o.y) / b), end_y - kFarEdgeInset};
  return w;
}

}  // namespace

ObstacleLayer::ObstacleLayer(const CostmapDef& def, const GridInfo& master_info, Polygon footprint)
    : def_(def),
      default_value_(def.track_unknown_space ? kCostUnknown : kCostFree),
      footprint_(std::move(footprint)) {
  grid_ = CostGrid(master_info, default_value_);
}

void ObstacleLayer::rememberHitsIn(std::vector<std::uint8_t> cells) {
  remembers_ = std::move(cells);
  hits_.reset();
}

void ObstacleLayer::clearOutside(const Pose2& robot, double side) {
  const GridInfo& g = grid_.info;
  // The kept square in cells, exclusive at both ends as costmap_2d's clearArea.
  const double x0 = (robot.x - side / 2 - g.origin_x) / g.resolution;
  const double x1 = (robot.x + side / 2 - g.origin_x) / g.resolution;
  const double y0 = (robot.y - side / 2 - g.origin_y) / g.resolution;
  const double y1 = (robot.y + side / 2 - g.origin_y) / g.resolution;
  const int start_x = static_cast<int>(std::floor(x0)), end_x = static_cast<int>(std::floor(x1));
  const int start_y = static_cast<int>(std::floor(y0)), end_y = static_cast<int>(std::floor(y1));
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      if (x > start_x && x < end_x && y > start_y && y < end_y) continue;
      grid_.at(x, y) = default_value_;
    }
  }
}

void ObstacleLayer::updateBounds(const Pose2& robot, const LaserScan* scan, WorldBounds& bounds) {
  if (def_.rolling_window) {
    scrollTo(grid_, robot.x - rollingSizeX(grid_.info) / 2, robot.y - rollingSizeY(grid_.info) / 2,
             default_value_);
  }
  if (scan != nullptr) {
    projectScan(*scan);
    const Vec2 origin{scan->origin.x, scan->origin.y};
    raytraceFreespace(origin, bounds);
    markReturns(origin, bounds);
  }
  if (def_.footprint_clearing) {
    placed_footprint_ = placeFootprint(footprint_, robot);
    for (const Vec2& p : placed_footprint_) bounds.touch(p.x, p.y);
  }
}

void ObstacleLayer::projectScan(const LaserScan& scan) {
  // Beam directions in the sensor frame are cached across scans of the same geometry, as
  // laser_geometry does, then turned by the sensor heading.
  if (beam_cos_.size() != scan.ranges.size() || beam_angle_min_ != scan.angle_min ||
      beam_angle_increment_ != scan.angle_increment) {
    beam_cos_.resize(scan.ranges.size());
    beam_sin_.resize(scan.ranges.size());
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      beam_cos_[i] = std::cos(scan.angleOf(i));
      beam_sin_[i] = std::sin(scan.angleOf(i));
    }
    beam_angle_min_ = scan.angle_min;
    beam_angle_increment_ = scan.angle_increment;
  }
  const double c = std::cos(scan.origin.theta);
  const double s = std::sin(scan.origin.theta);
  // Written through a pointer into room for every beam, then cut to the points made: stores
  // through push_back would reload the scan and the vector's ends for every beam.
  const std::size_t n = scan.ranges.size();
  points_.resize(n);
  Vec2* out = points_.data();
  std::size_t made = 0;
  const double range_min = scan.range_min;
  const double range_max = scan.range_max;
  const Vec2 o{scan.origin.x, scan.origin.y};
  const float* ranges = scan.ranges.data();
  const double* beam_cos = beam_cos_.data();
  const double* beam_sin = beam_sin_.data();
  for (std::size_t i = 0; i < n; ++i) {
    double r = ranges[i];
    if (std::isinf(r) && r > 0.0) r = range_max - kInfEpsilon;
    if (!(r >= range_min && r < range_max)) continue;  // also drops NaN
    const double bx = r * beam_cos[i];
    const double by = r * beam_sin[i];
    out[made++] = {o.x + bx * c - by * s, o.y + bx * s + by * c};
  }
  points_.resize(made);
}

void ObstacleLayer::raytraceFreespace(const Vec2 origin, WorldBounds& grown) {
  // Copies: the cell stores could alias the grid geometry and the bounds, which would then be
  // reloaded for every ray.
  const GridInfo info = grid_.info;
  WorldBounds bounds = grown;
  int x0 = 0;
  int y0 = 0;
  if (!worldToMap(info, origin.x, origin.y, x0, y0)) return;
  bounds.touch(origin.x, origin.y);
  const double range = def_.raytrace_range;
  const int max_cells = cellDistance(range, info.resolution);
  const double range_sq = range * range;
  std::uint8_t* cells = grid_.data.data();
  const std::uint8_t* remembers = remembered();
  Vec2 end;
  // The walk depends only on the two cells, so a ray ending in the cell the previous one ended in
  // clears nothing new: neighbouring beams share an end cell out to many metres. Where a
  // remembered hit makes the clearing depend on the ray's exact end, that holds only if the
  // previous walk cleared every cell it crossed.
  int last_x1 = -1, last_y1 = -1;
  bool kept = false;
  auto clear = [&](int index) { cells[index] = kCostFree; };
  auto clear_remembered = [&](int index) {
    if (remembers[index] && cells[index] == kCostLethal && !seesThroughHit(index, origin, end)) {
      kept = true;
      return;
    }
    cells[index] = kCostFree;
  };
  for (const Vec2& p : points_) {
    const Vec2 w = clipToMap(origin, p, info);
    int x1 = 0;
    int y1 = 0;
    if (!worldToMap(info, w.x, w.y, x1, y1)) continue;
    end = w;
    if (kept || x1 != last_x1 || y1 != last_y1) {
      kept = false;
      if (remembers != nullptr) {
        raytraceLine(clear_remembered, x0, y0, x1, y1, info.width, max_cells);
      } else {
        raytraceLine(clear, x0, y0, x1, y1, info.width, max_cells);
      }
    }
    last_x1 = x1;
    last_y1 = y1;
    // The bounds grow by the ray end, truncated to the raytrace range.
    const double dx = w.x - origin.x;
    const double dy = w.y - origin.y;
    const double len_sq = dx * dx + dy * dy;
    if (len_sq <= range_sq) {
      bounds.touch(w.x, w.y);
    } else {
      const double scale = range / std::sqrt(len_sq);
      bounds.touch(origin.x + dx * scale, origin.y + dy * scale);
    }
  }
  grown = bounds;
}

bool ObstacleLayer::seesThroughHit(int index, const Vec2& origin, const Vec2& end) const {
  const Hit hit = hits_[static_cast<std::size_t>(index)];
  const double ux = end.x - origin.x;
  const double uy = end.y - origin.y;
  const double hx = hit.x - origin.x;
  const double hy = hit.y - origin.y;
  const double length_sq = ux * ux + uy * uy;
  const double along = hx * ux + hy * uy;  // |u| times the hit's distance along the ray
  if (along < 0.0 || length_sq <= 0.0) return false;
  const double length = std::sqrt(length_sq);
  if (length - along / length < def_.through_hit_beyond) return false;
  const double across = (hx * uy - hy * ux) / length;
  const double tolerance = 0.25 * grid_.info.resolution;
  return across * across <= tolerance * tolerance;
}

void ObstacleLayer::markReturns(const Vec2 origin, WorldBounds& grown) {
  // Copies, as in raytraceFreespace.
  const GridInfo info = grid_.info;
  WorldBounds bounds = grown;
  std::uint8_t* cells = grid_.data.data();
  Hit* hits = hits_.get();
  const std::uint8_t* remembers = remembered();
  const double range_sq = def_.obstacle_range * def_.obstacle_range;
  for (const Vec2& p : points_) {
    const double dx = p.x - origin.x;
    const double dy = p.y - origin.y;
    if (dx * dx + dy * dy >= range_sq) continue;
    int mx = 0;
    int my = 0;
    if (!worldToMap(info, p.x, p.y, mx, my)) continue;
    const std::size_t i = info.index(mx, my);
    cells[i] = kCostLethal;
    // Only where remembered: most returns hit known walls, and a store there would touch (and
    // have the kernel zero) pages of the 16 bytes a cell array that nothing reads.
    if (remembers != nullptr && remembers[i] != 0) {
      if (hits == nullptr) {
        hits_.reset(new Hit[remembers_.size()]);
        hits = hits_.get();
      }
      hits[i] = {p.x, p.y};
    }
    bounds.touch(p.x, p.y);
  }
  grown = bounds;
}

void ObstacleLayer::updateCosts(CostGrid& master, const CellBox& box) {
  if (def_.footprint_clearing) fillConvexPolygon(grid_, placed_footprint_, kCostFree);
  // Locals: byte stores may alias anything, which would keep the loops from vectorising.
  const auto n = static_cast<std::size_t>(box.x1 - box.x0);
  for (int y = box.y0; y < box.y1; ++y) {
    const std::uint8_t* in = &grid_.data[grid_.info.index(box.x0, y)];
    std::uint8_t* out = &master.data[master.info.index(box.x0, y)];
    for (std::size_t i = 0; i < n; ++i) {
      // Unknown layer cells are skipped; an unknown master cell takes the layer's value: adding
      // one (255 wraps to 0) makes that a plain max.
      const std::uint8_t v = in[i];
      const std::uint8_t m = out[i];
      const auto merged =
          static_cast<std::uint8_t>(std::max<std::uint8_t>(static_cast<std::uint8_t>(m + 1),
                                                           static_cast<std::uint8_t>(v + 1)) -
                                    1);
      out[i] = v == kCostUnknown ? m : merged;
    }
  }
}

}  // namespace mrpb::costmap
