#include "mrpb/distance_field.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "mrpb/plugin/distance_transform.hpp"

namespace mrpb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Keys' cubic convolution weights (a = -0.5) for the samples at -1, 0, 1, 2 around t in [0, 1).
std::array<double, 4> cubicWeights(double t) {
  const double t2 = t * t;
  const double t3 = t2 * t;
  return {0.5 * (-t3 + 2.0 * t2 - t), 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0),
          0.5 * (-3.0 * t3 + 4.0 * t2 + t), 0.5 * (t3 - t2)};
}

}  // namespace

template <class Allocator>
Grid<double, Allocator> squaredDistanceTransform(const Grid<std::uint8_t>& obstacles) {
  const GridInfo& info = obstacles.info;
  Grid<double, Allocator> out(info, kInf);
  if (info.width <= 0 || info.height <= 0) return out;
  const auto w = static_cast<std::size_t>(info.width);
  // Along columns the nearest obstacle is the nearer of the last one below and the next one
  // above: two sweeps over whole rows (contiguous), the distances exact small integers.
  for (int my = 0; my < info.height; ++my) {
    const std::uint8_t* obstacle = &obstacles.data[info.index(0, my)];
    double* row = &out.at(0, my);
    const double* below = my > 0 ? row - w : nullptr;
    for (std::size_t x = 0; x < w; ++x)
      row[x] = obstacle[x] != 0 ? 0.0 : (below != nullptr ? below[x] + 1.0 : kInf);
  }
  for (int my = info.height - 2; my >= 0; --my) {
    double* row = &out.at(0, my);
    const double* above = row + w;
    for (std::size_t x = 0; x < w; ++x) row[x] = std::min(row[x], above[x] + 1.0);
  }
  for (double& d : out.data) d *= d;
  plugin::LowerEnvelope envelope(kInf);
  std::vector<double> line(w);
  for (int my = 0; my < info.height; ++my) {
    double* row = &out.at(0, my);
    std::copy(row, row + info.width, line.begin());
    envelope.transform(line, {row, w});
  }
  return out;
}

template Grid<double> squaredDistanceTransform(const Grid<std::uint8_t>&);
template Grid<double, HugePageAllocator<double>> squaredDistanceTransform(
    const Grid<std::uint8_t>&);

DistanceField::DistanceField(const OccupancyGrid& map) {
  Grid<std::uint8_t> obstacles(map.info, 0);
  for (std::size_t i = 0; i < map.data.size(); ++i) {
    obstacles.data[i] = map.data[i] >= kOccupancyOccupied ? 1 : 0;
    has_obstacle_ = has_obstacle_ || obstacles.data[i] != 0;
  }
  distance_ = squaredDistanceTransform<HugePageAllocator<double>>(obstacles);
  for (double& d : distance_.data) d = std::sqrt(d) * map.info.resolution;
}

double DistanceField::distance(double wx, double wy) const {
  const GridInfo& g = distance_.info;
  if (!has_obstacle_ || g.width <= 0 || g.height <= 0) return kInf;
  const double qx = std::clamp(wx, g.origin_x, g.origin_x + g.sizeX());
  const double qy = std::clamp(wy, g.origin_y, g.origin_y + g.sizeY());
  const double outside = std::hypot(wx - qx, wy - qy);
  return interpolate(qx, qy) + outside;
}

double DistanceField::sample(int mx, int my) const {
  const GridInfo& g = distance_.info;
  if (g.contains(mx, my)) return distance_.at(mx, my);
  // Beyond the border, extend the field linearly from the two outermost cells, so that planes
  // (a wall's distance profile) stay exact and the cubic does not overshoot at the border.
  if (mx < 0 || mx >= g.width) {
    const int edge = mx < 0 ? 0 : g.width - 1;
    const int inner = std::clamp(mx < 0 ? 1 : g.width - 2, 0, g.width - 1);
    const double e = sample(edge, my);
    return e + std::abs(mx - edge) * (e - sample(inner, my));
  }
  const int edge = my < 0 ? 0 : g.height - 1;
  const int inner = std::clamp(my < 0 ? 1 : g.height - 2, 0, g.height - 1);
  const double e = sample(mx, edge);
  return e + std::abs(my - edge) * (e - sample(mx, inner));
}

double DistanceField::interpolate(double wx, double wy) const {
  const GridInfo& g = distance_.info;
  // Continuous cell coordinates with cell centres at integers.
  const double u = (wx - g.origin_x) / g.resolution - 0.5;
  const double w = (wy - g.origin_y) / g.resolution - 0.5;
  const int i = static_cast<int>(std::floor(u));
  const int j = static_cast<int>(std::floor(w));
  const std::array<double, 4> wu = cubicWeights(u - i);
  const std::array<double, 4> ww = cubicWeights(w - j);
  const bool inside = i >= 1 && j >= 1 && i + 2 < g.width && j + 2 < g.height;
  double sum = 0.0;
  for (int b = 0; b < 4; ++b) {
    double row = 0.0;
    for (int a = 0; a < 4; ++a) {
      const int mx = i - 1 + a;
      const int my = j - 1 + b;
      row += wu[a] * (inside ? distance_.at(mx, my) : sample(mx, my));
    }
    sum += ww[b] * row;
  }
  return std::max(0.0, sum);
}

}  // namespace mrpb
