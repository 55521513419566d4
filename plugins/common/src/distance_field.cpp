#include "mrpb/plugin/distance_field.hpp"

#include <algorithm>
#include <cmath>

namespace mrpb::plugin {

void squaredDistance1d(std::span<const double> f, std::span<double> d) {
  const int n = static_cast<int>(f.size());
  std::vector<int> v(n);         // parabola vertices of the lower envelope
  std::vector<double> z(n + 1);  // boundaries between envelope parabolas
  int k = -1;
  auto intersect = [&](int q, int p) {
    return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * q - 2.0 * p);
  };
  for (int q = 0; q < n; ++q) {
    if (f[q] >= kFarSquared) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -HUGE_VAL;
      z[1] = HUGE_VAL;
      continue;
    }
    double s = intersect(q, v[k]);
    while (k > 0 && s <= z[k]) s = intersect(q, v[--k]);
    // s <= z[0] = -inf cannot happen, so k = 0 always keeps its parabola.
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = HUGE_VAL;
  }
  if (k < 0) {
    std::fill(d.begin(), d.end(), kFarSquared);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double dq = q - v[j];
    d[q] = dq * dq + f[v[j]];
  }
}

namespace {

constexpr double kHalfDiagonal = 0.70710678118654752;  // sqrt(2) / 2, in cells

bool isObstacle(std::uint8_t cost, const ObstacleRuleDef& rule) {
  if (cost == MRPB_COST_UNKNOWN) return rule.unknown_is_obstacle;
  return cost >= rule.lethal_threshold;
}

}  // namespace

void DistanceField::build(const mrpb_costmap_view& view, const ObstacleRuleDef& rule) {
  width_ = static_cast<int>(view.width);
  height_ = static_cast<int>(view.height);
  resolution_ = view.resolution;
  origin_x_ = view.origin_x;
  origin_y_ = view.origin_y;
  const std::size_t cells = static_cast<std::size_t>(width_) * height_;
  std::vector<double> sq(cells);
  for (std::size_t i = 0; i < cells; ++i)
    sq[i] = isObstacle(view.data[i], rule) ? 0.0 : kFarSquared;

  std::vector<double> line_in(std::max(width_, height_));
  std::vector<double> line_out(line_in.size());
  for (int x = 0; x < width_; ++x) {  // columns first, then rows of that result
    for (int y = 0; y < height_; ++y) line_in[y] = sq[std::size_t(y) * width_ + x];
    squaredDistance1d({line_in.data(), std::size_t(height_)},
                      {line_out.data(), std::size_t(height_)});
    for (int y = 0; y < height_; ++y) sq[std::size_t(y) * width_ + x] = line_out[y];
  }
  distance_.resize(cells);
  for (int y = 0; y < height_; ++y) {
    std::span<const double> row(sq.data() + std::size_t(y) * width_, std::size_t(width_));
    squaredDistance1d(row, {line_out.data(), std::size_t(width_)});
    for (int x = 0; x < width_; ++x) {
      distance_[std::size_t(y) * width_ + x] = std::sqrt(line_out[x]) * resolution_;
    }
  }
}

bool DistanceField::containsPoint(double wx, double wy) const {
  const double gx = (wx - origin_x_) / resolution_;
  const double gy = (wy - origin_y_) / resolution_;
  return gx >= 0.0 && gy >= 0.0 && gx < width_ && gy < height_;
}

// The bilinear interpolation of the centre distances, less half a cell diagonal (a square's nearest
// point lies within that of its centre). Interpolating overstates the centre distance a little
// near concave obstacles; tests/unit/ompl/distance_field_test.cpp bounds what is left at a fifth
// of a cell, which the planners' clearance margin covers.
double DistanceField::clearance(double wx, double wy) const {
  if (!containsPoint(wx, wy)) return 0.0;
  // Grid coordinates of the point relative to the cell centres.
  const double gx = std::clamp((wx - origin_x_) / resolution_ - 0.5, 0.0, width_ - 1.0);
  const double gy = std::clamp((wy - origin_y_) / resolution_ - 0.5, 0.0, height_ - 1.0);
  const int x0 = std::min(static_cast<int>(gx), width_ - 2 < 0 ? 0 : width_ - 2);
  const int y0 = std::min(static_cast<int>(gy), height_ - 2 < 0 ? 0 : height_ - 2);
  const int x1 = std::min(x0 + 1, width_ - 1);
  const int y1 = std::min(y0 + 1, height_ - 1);
  const double tx = gx - x0;
  const double ty = gy - y0;
  const double bottom = (1 - tx) * cellDistance(x0, y0) + tx * cellDistance(x1, y0);
  const double top = (1 - tx) * cellDistance(x0, y1) + tx * cellDistance(x1, y1);
  return std::max(0.0, (1 - ty) * bottom + ty * top - kHalfDiagonal * resolution_);
}

}  // namespace mrpb::plugin
