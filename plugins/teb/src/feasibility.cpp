#include "mrpb/teb/feasibility.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "mrpb/plugin/costmap_view.hpp"
#include "mrpb/plugin/footprint.hpp"
#include "mrpb/plugin/grid_walk.hpp"

namespace mrpb::teb {

namespace {

using plugin::kCircleFootprintVertices;

// Bresenham over the cells from (x0, y0) to (x1, y1); false at the first lethal cell.
bool lineFree(const plugin::CostmapView& map, int x0, int y0, int x1, int y1) {
  for (plugin::LineIterator it(x0, y0, x1, y1); it.valid(); it.advance())
    if (map.contains(it.x(), it.y()) && map.cost(it.x(), it.y()) == MRPB_COST_LETHAL) return false;
  return true;
}

// Whether the segment from a to b passes through no lethal cell: every cell it touches is
// visited (Amanatides & Woo's traversal), so it cannot slip diagonally between two cells.
bool segmentFree(const plugin::CostmapView& map, const Pose2& a, const Pose2& b) {
  const double fx = (a.x - map.originX()) / map.resolution();
  const double fy = (a.y - map.originY()) / map.resolution();
  const double dx = (b.x - a.x) / map.resolution(), dy = (b.y - a.y) / map.resolution();
  int i = static_cast<int>(std::floor(fx)), j = static_cast<int>(std::floor(fy));
  const int i_end = static_cast<int>(std::floor(fx + dx));
  const int j_end = static_cast<int>(std::floor(fy + dy));
  const int si = dx > 0.0 ? 1 : -1, sj = dy > 0.0 ? 1 : -1;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  // Segment parameter at the next vertical / horizontal cell border, and per cell.
  const double step_x = dx != 0.0 ? 1.0 / std::abs(dx) : kNever;
  const double step_y = dy != 0.0 ? 1.0 / std::abs(dy) : kNever;
  double tx = dx > 0.0 ? (i + 1 - fx) * step_x : dx < 0.0 ? (fx - i) * step_x : kNever;
  double ty = dy > 0.0 ? (j + 1 - fy) * step_y : dy < 0.0 ? (fy - j) * step_y : kNever;
  while (true) {
    if (map.contains(i, j) && map.cost(i, j) == MRPB_COST_LETHAL) return false;
    if (i == i_end && j == j_end) return true;
    if (j == j_end || (i != i_end && tx < ty)) {
      i += si;
      tx += step_x;
    } else {
      j += sj;
      ty += step_y;
    }
  }
}

}  // namespace

bool footprintFree(const mrpb_costmap_view& costmap, const Pose2& pose, double radius) {
  const plugin::CostmapView map(costmap);
  int cx, cy;
  if (!map.worldToMap(pose.x, pose.y, cx, cy)) return false;
  std::array<int, 2 * kCircleFootprintVertices> cells;
  for (int k = 0; k < kCircleFootprintVertices; ++k) {
    const double a = plugin::circleFootprintAngle(k, pose.theta);
    cells[2 * k] = static_cast<int>(
        std::floor((pose.x + radius * std::cos(a) - map.originX()) / map.resolution()));
    cells[2 * k + 1] = static_cast<int>(
        std::floor((pose.y + radius * std::sin(a) - map.originY()) / map.resolution()));
  }
  for (int k = 0; k < kCircleFootprintVertices; ++k) {
    const int next = (k + 1) % kCircleFootprintVertices;
    if (!lineFree(map, cells[2 * k], cells[2 * k + 1], cells[2 * next], cells[2 * next + 1])) {
      return false;
    }
  }
  return true;
}

bool bandFeasible(const mrpb_costmap_view& costmap, const Band& band, double radius,
                  int look_ahead) {
  if (band.empty()) return false;
  const int last = look_ahead < 0 || look_ahead >= band.size() ? band.size() - 1 : look_ahead;
  const double inscribed = plugin::circleFootprintInscribedRadius(radius);
  for (int i = 0; i <= last; ++i) {
    const Pose2& p = band.poses[i];
    if (!footprintFree(costmap, p, radius)) return false;
    if (i == last) break;
    const Pose2& q = band.poses[i + 1];
    const double dtheta = normalizeAngle(q.theta - p.theta);
    const double step = distance(p, q);
    // TEB's min_resolution_collision_check_angular default is pi.
    const int extra = std::max(static_cast<int>(std::ceil(std::abs(dtheta) / std::numbers::pi)),
                               static_cast<int>(std::ceil(step / inscribed))) -
                      1;
    for (int s = 1; s <= extra; ++s) {
      const double f = static_cast<double>(s) / (extra + 1);
      const Pose2 mid{p.x + f * (q.x - p.x), p.y + f * (q.y - p.y),
                      normalizeAngle(p.theta + f * dtheta)};
      if (!footprintFree(costmap, mid, radius)) return false;
    }
  }
  return true;
}

bool bandPathFree(const mrpb_costmap_view& costmap, const Band& band) {
  const plugin::CostmapView map(costmap);
  for (int i = 0; i + 1 < band.size(); ++i) {
    if (!segmentFree(map, band.poses[i], band.poses[i + 1])) return false;
  }
  return true;
}

}  // namespace mrpb::teb
