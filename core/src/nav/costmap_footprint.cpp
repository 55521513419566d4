#include "costmap_footprint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "costmap_raytrace.hpp"
#include "costmap_window.hpp"

namespace mrpb::costmap {
namespace {

double distanceToSegment(const Vec2& a, const Vec2& b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double len_sq = dx * dx + dy * dy;
  double t = len_sq > 0.0 ? -(a.x * dx + a.y * dy) / len_sq : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(a.x + t * dx, a.y + t * dy);
}

}  // namespace

double inscribedRadius(const Polygon& footprint) {
  double r = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < footprint.size(); ++i) {
    const Vec2& a = footprint[i];
    const Vec2& b = footprint[(i + 1) % footprint.size()];
    r = std::min({r, std::hypot(a.x, a.y), distanceToSegment(a, b)});
  }
  return r;
}

Polygon placeFootprint(const Polygon& footprint, const Pose2& pose) {
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  Polygon placed;
  placed.reserve(footprint.size());
  for (const Vec2& p : footprint) {
    placed.push_back({pose.x + p.x * c - p.y * s, pose.y + p.x * s + p.y * c});
  }
  return placed;
}

void fillConvexPolygon(Grid<std::uint8_t>& grid, const Polygon& world_polygon, std::uint8_t value) {
  const GridInfo& info = grid.info;
  std::vector<int> cx(world_polygon.size());
  std::vector<int> cy(world_polygon.size());
  for (std::size_t i = 0; i < world_polygon.size(); ++i) {
    if (!worldToMap(info, world_polygon[i].x, world_polygon[i].y, cx[i], cy[i])) return;
  }
  if (world_polygon.size() < 3) return;

  // The outline gives, per column, the lowest and highest cell; the column between is inside.
  const auto [min_x, max_x] = std::minmax_element(cx.begin(), cx.end());
  const int x_lo = *min_x;
  std::vector<int> col_lo(static_cast<std::size_t>(*max_x - x_lo + 1), info.height);
  std::vector<int> col_hi(col_lo.size(), -1);
  auto outline = [&](int index) {
    const int x = index % info.width;
    const int y = index / info.width;
    const auto c = static_cast<std::size_t>(x - x_lo);
    col_lo[c] = std::min(col_lo[c], y);
    col_hi[c] = std::max(col_hi[c], y);
  };
  for (std::size_t i = 0; i < cx.size(); ++i) {
    const std::size_t j = (i + 1) % cx.size();
    raytraceLine(outline, cx[i], cy[i], cx[j], cy[j], info.width);
  }
  for (std::size_t c = 0; c < col_lo.size(); ++c) {
    for (int y = col_lo[c]; y <= col_hi[c]; ++y) {
      grid.at(x_lo + static_cast<int>(c), y) = value;
    }
  }
}

}  // namespace mrpb::costmap
