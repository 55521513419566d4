// Ray casting works in cell units (the grid's origin at 0, one cell = 1), so a cell's index is
// the integer part of a coordinate. A ray heading into quadrant q only meets cells on that side
// of its current cell, so each cell stores, per quadrant, the side k of the largest obstacle-free
// square that has the cell as its corner and extends into q. The ray leaves that square in one
// step through one of its two far faces, and the face fixes the next cell exactly (k = 1 is an
// Amanatides-Woo step): the first obstacle cell is found at the parameter where the ray enters
// it, as a plain grid traversal would find it, in far fewer steps across open space.
#include "mrpb/laser.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "mrpb/error.hpp"

namespace mrpb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kFar = 255;  // clearance saturation, cells

void require(bool ok, const std::string& what) {
  if (!ok) throw Error("laser definition: " + what);
}

// Side of the largest free square with corner cell (x, y) extending toward (sx, sy) (the
// classic maximal-square recurrence); space beyond the grid is free. Saturates at kFar.
// Rows are swept starting at the edge the squares face, each against the row done before it.
// Rows are held padded by one kFar cell each side (the space beyond the grid), so that cell x
// sits at x + 1 and its neighbour toward sx at x + 1 + sx. The bound from the row done before
// and the cell's own occupancy takes a pass that vectorises; only the run along the row is
// sequential.
void freeSquareTable(const OccupancyGrid& grid, int sx, int sy, std::uint8_t* side) {
  const GridInfo& g = grid.info;
  const auto w = static_cast<std::size_t>(g.width);
  std::vector<std::uint8_t> done(w + 2, kFar), row(w + 2, kFar), cap(w);
  for (int j = 0; j < g.height; ++j) {
    const int y = sy > 0 ? g.height - 1 - j : j;
    const std::int8_t* occupancy = &grid.data[g.index(0, y)];
    const std::uint8_t* above = &done[1];
    const std::uint8_t* above_next = &done[static_cast<std::size_t>(1 + sx)];
    for (std::size_t x = 0; x < w; ++x) {
      const std::uint8_t m = std::min(std::min(above[x], above_next[x]), std::uint8_t{kFar - 1});
      cap[x] = isObstacleCell(occupancy[x]) ? 0 : static_cast<std::uint8_t>(m + 1);
    }
    if (sx > 0) {
      for (std::size_t x = w; x-- > 0;)
        row[x + 1] = static_cast<std::uint8_t>(std::min<int>(cap[x], row[x + 2] + 1));
    } else {
      for (std::size_t x = 0; x < w; ++x)
        row[x + 1] = static_cast<std::uint8_t>(std::min<int>(cap[x], row[x] + 1));
    }
    std::copy_n(&row[1], w, side + g.index(0, y));
    std::swap(done, row);
  }
}

// Parameter interval [enter, exit] of the ray o + t d inside the box [0, w] x [0, h].
bool clipToBox(double ox, double oy, double dx, double dy, double w, double h, double& enter,
               double& exit) {
  enter = 0.0;
  exit = kInf;
  const auto slab = [&](double o, double d, double size) {
    if (d == 0.0) return o >= 0.0 && o <= size;
    double t0 = (0.0 - o) / d;
    double t1 = (size - o) / d;
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    exit = std::min(exit, t1);
    return enter <= exit;
  };
  return slab(ox, dx, w) && slab(oy, dy, h);
}

// A ray o + t d in cell units, with the inverses of d's components and its last parameter.
struct Ray {
  double ox, oy, dx, dy;
  double inv_x, inv_y;
  double t_max;
};

// castGrid's walk from cell (cx, cy) at parameter t, for rays toward +x iff PosX and toward +y
// iff PosY: fixing the quadrant leaves one face per axis to test and one grid edge per step.
template <bool PosX, bool PosY>
double walkSquares(const std::uint8_t* side, int w, int h, const Ray& r, double t, int cx, int cy) {
  for (;;) {
    const int k = side[static_cast<std::size_t>(cy) * static_cast<std::size_t>(w) +
                       static_cast<std::size_t>(cx)];
    if (k == 0) return t;
    // The square spans cells [cx, cx + k) toward +x, (cx - k, cx] toward -x; likewise in y.
    const int lo_x = PosX ? cx : cx - k + 1;
    const int lo_y = PosY ? cy : cy - k + 1;
    const double tx = ((PosX ? cx + k : lo_x) - r.ox) * r.inv_x;
    const double ty = ((PosY ? cy + k : lo_y) - r.oy) * r.inv_y;
    // Up to t_max the ray is inside the grid's box, so coordinates are >= 0 (up to rounding)
    // and truncation is the floor. The cell across the face only leaves the grid on the side
    // the ray heads to.
    if (tx < ty) {
      t = tx;
      if (t > r.t_max) return kInf;
      cx = PosX ? cx + k : cx - k;
      cy = std::clamp(static_cast<int>(r.oy + t * r.dy), lo_y, lo_y + k - 1);
    } else {
      t = ty;
      if (t > r.t_max) return kInf;
      cy = PosY ? cy + k : cy - k;
      cx = std::clamp(static_cast<int>(r.ox + t * r.dx), lo_x, lo_x + k - 1);
    }
    if (PosX ? cx >= w : cx < 0) return kInf;
    if (PosY ? cy >= h : cy < 0) return kInf;
  }
}

// A scan's sensor position in cell units, with what all its beams share.
struct Origin {
  double x, y;
  double range;  // range_max in cells
  bool inside;   // within the grid's box [0, w] x [0, h], so that beams start in (cx, cy)
  int cx, cy;
};

// One beam's hit parameter from o toward (dx, dy), or +inf.
double castGrid(const LaserGrid& grid, const Origin& o, double dx, double dy) {
  const int w = grid.info().width;
  const int h = grid.info().height;
  double t = 0.0;
  double t_leave = kInf;
  int cx = o.cx;
  int cy = o.cy;
  // A zero component never reaches a face: its inverse is +inf whatever the sign of zero.
  const bool pos_x = dx >= 0.0;
  const bool pos_y = dy >= 0.0;
  if (o.inside) {
    // clipToBox's exit from inside the box: the faces the ray heads to.
    if (dx != 0.0) t_leave = std::min(t_leave, ((pos_x ? w : 0) - o.x) / dx);
    if (dy != 0.0) t_leave = std::min(t_leave, ((pos_y ? h : 0) - o.y) / dy);
  } else {
    if (!clipToBox(o.x, o.y, dx, dy, w, h, t, t_leave)) return kInf;
    // The entry point lies in the box up to rounding, so truncation clamps as the floor would
    // (both give 0 on (-1, 0)).
    cx = std::clamp(static_cast<int>(o.x + t * dx), 0, w - 1);
    cy = std::clamp(static_cast<int>(o.y + t * dy), 0, h - 1);
  }
  const double t_max = std::min(t_leave, o.range);
  if (t > t_max) return kInf;
  const Ray ray{o.x, o.y, dx, dy, dx != 0.0 ? 1.0 / dx : kInf, dy != 0.0 ? 1.0 / dy : kInf, t_max};
  const std::uint8_t* side = grid.freeSquares((pos_x ? 0 : 1) | (pos_y ? 0 : 2));
  if (pos_x) {
    return pos_y ? walkSquares<true, true>(side, w, h, ray, t, cx, cy)
                 : walkSquares<true, false>(side, w, h, ray, t, cx, cy);
  }
  return pos_y ? walkSquares<false, true>(side, w, h, ray, t, cx, cy)
               : walkSquares<false, false>(side, w, h, ray, t, cx, cy);
}

}  // namespace

LaserGrid::LaserGrid(const OccupancyGrid& truth) : info_(truth.info) {
  require(truth.info.resolution > 0.0, "grid resolution must be > 0");
  require(truth.data.size() == truth.info.size(), "grid data size must be width * height");
  free_squares_.resize(4 * truth.info.size());
  for (int q = 0; q < 4; ++q)
    freeSquareTable(truth, q & 1 ? -1 : 1, q & 2 ? -1 : 1,
                    free_squares_.data() + static_cast<std::size_t>(q) * truth.info.size());
}

Laser::Laser(const LaserDef& def, const OccupancyGrid& truth)
    : Laser(def, std::make_shared<const LaserGrid>(truth)) {}

Laser::Laser(const LaserDef& def, std::shared_ptr<const LaserGrid> grid)
    : def_(def), grid_(std::move(grid)), noise_rng_(def.noise_seed) {
  require(def.beam_count >= 1, "beam_count must be >= 1");
  require(std::isfinite(def.angle_min) && std::isfinite(def.angle_max) &&
              def.angle_max >= def.angle_min && def.angle_max - def.angle_min <= kTwoPi,
          "needs angle_min <= angle_max within one turn");
  require(def.range_min >= 0.0 && def.range_max > def.range_min && std::isfinite(def.range_max),
          "needs 0 <= range_min < range_max < inf");
  require(def.noise_stddev >= 0.0, "noise_stddev must be >= 0");
  require(grid_ != nullptr, "needs a grid");
  angle_increment_ =
      def.beam_count > 1 ? (def.angle_max - def.angle_min) / (def.beam_count - 1) : 0.0;
  beam_cos_.resize(static_cast<std::size_t>(def.beam_count));
  beam_sin_.resize(beam_cos_.size());
  for (std::size_t i = 0; i < beam_cos_.size(); ++i) {
    const double a = def.angle_min + static_cast<double>(i) * angle_increment_;
    beam_cos_[i] = std::cos(a);
    beam_sin_[i] = std::sin(a);
  }
}

void Laser::castPedestrian(const Pose2& sensor, const PedestrianState& p,
                           std::vector<float>& ranges) const {
  const double mx = p.position.x - sensor.x;
  const double my = p.position.y - sensor.y;
  const double dist2 = mx * mx + my * my;
  const double r2 = p.radius * p.radius;
  const int n = def_.beam_count;
  if (dist2 <= r2) {  // the sensor is inside the disc: every beam returns at once
    std::fill(ranges.begin(), ranges.end(), 0.0f);
    return;
  }
  // Beams whose angle lies within the disc's angular half-width of its bearing (one beam of
  // slack each side for rounding; the exact intersection test decides).
  const double half = std::asin(p.radius / std::sqrt(dist2));
  double lo = std::atan2(my, mx) - sensor.theta - half - def_.angle_min;
  lo -= kTwoPi * std::floor(lo / kTwoPi);
  const double c = std::cos(sensor.theta);
  const double s = std::sin(sensor.theta);
  for (const double start : {lo, lo - kTwoPi}) {
    int j0 = 0;
    int j1 = n - 1;
    if (angle_increment_ > 0.0) {
      j0 = std::max(j0, static_cast<int>(std::ceil(start / angle_increment_)) - 1);
      j1 = std::min(j1, static_cast<int>(std::floor((start + 2.0 * half) / angle_increment_)) + 1);
    }
    for (int j = j0; j <= j1; ++j) {
      const auto i = static_cast<std::size_t>(j);
      const double ux = c * beam_cos_[i] - s * beam_sin_[i];
      const double uy = s * beam_cos_[i] + c * beam_sin_[i];
      const double along = mx * ux + my * uy;
      const double disc = r2 - (dist2 - along * along);
      if (along <= 0.0 || disc < 0.0) continue;
      const auto hit = static_cast<float>(along - std::sqrt(disc));
      ranges[i] = std::min(ranges[i], hit);
    }
    if (angle_increment_ == 0.0) break;
  }
}

void Laser::scan(const Pose2& sensor, std::span<const PedestrianState> pedestrians,
                 LaserScan& out) const {
  out.origin = sensor;
  out.angle_min = def_.angle_min;
  out.angle_increment = angle_increment_;
  out.range_min = def_.range_min;
  out.range_max = def_.range_max;
  out.ranges.resize(static_cast<std::size_t>(def_.beam_count));
  const GridInfo& info = grid_->info();
  Origin o;
  o.x = (sensor.x - info.origin_x) / info.resolution;
  o.y = (sensor.y - info.origin_y) / info.resolution;
  o.range = def_.range_max / info.resolution;
  o.inside = o.x >= 0.0 && o.x <= info.width && o.y >= 0.0 && o.y <= info.height;
  // From inside, every beam starts at t = 0 in the sensor's cell.
  o.cx = o.inside ? std::min(static_cast<int>(o.x), info.width - 1) : 0;
  o.cy = o.inside ? std::min(static_cast<int>(o.y), info.height - 1) : 0;
  const double c = std::cos(sensor.theta);
  const double s = std::sin(sensor.theta);
  for (std::size_t i = 0; i < out.ranges.size(); ++i) {
    const double dx = c * beam_cos_[i] - s * beam_sin_[i];
    const double dy = s * beam_cos_[i] + c * beam_sin_[i];
    out.ranges[i] = static_cast<float>(castGrid(*grid_, o, dx, dy) * info.resolution);
  }
  for (const PedestrianState& p : pedestrians) castPedestrian(sensor, p, out.ranges);
  const double sigma = def_.noise_stddev;
  std::normal_distribution<double> noise(0.0, sigma > 0.0 ? sigma : 1.0);
  for (float& r : out.ranges) {
    if (!std::isfinite(r)) continue;
    double noisy = r;
    if (sigma > 0.0) noisy += noise(noise_rng_);
    if (noisy > def_.range_max) {
      r = std::numeric_limits<float>::infinity();
    } else if (noisy < def_.range_min) {
      r = -std::numeric_limits<float>::infinity();
    } else {
      r = static_cast<float>(noisy);
    }
  }
}

}  // namespace mrpb
