#include "mrpb/plugin/distance_field.hpp"

#include <algorithm>
#include <cmath>

#include "mrpb/plugin/distance_transform.hpp"

namespace mrpb::plugin {

namespace {

// What a cell with no obstacle in its line holds: far beyond any window, and finite, so that
// the square root below stays finite.
constexpr double kFarSquared = 1e20;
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

  LowerEnvelope envelope(kFarSquared);
  std::vector<double> line_in(std::max(width_, height_));
  std::vector<double> line_out(line_in.size());
  for (int x = 0; x < width_; ++x) {  // columns first, then rows of that result
    for (int y = 0; y < height_; ++y) line_in[y] = sq[std::size_t(y) * width_ + x];
    envelope.transform({line_in.data(), std::size_t(height_)},
                       {line_out.data(), std::size_t(height_)});
    for (int y = 0; y < height_; ++y) sq[std::size_t(y) * width_ + x] = line_out[y];
  }
  distance_.resize(cells);
  for (int y = 0; y < height_; ++y) {
    std::span<const double> row(sq.data() + std::size_t(y) * width_, std::size_t(width_));
    envelope.transform(row, {line_out.data(), std::size_t(width_)});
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
