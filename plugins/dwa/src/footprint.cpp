#include "mrpb/dwa/footprint.hpp"

#include <algorithm>
#include <cmath>

#include "mrpb/plugin/grid_walk.hpp"

namespace mrpb::dwa {

double pointCost(const mrpb::plugin::CostmapView& map, int mx, int my) {
  const std::uint8_t c = map.cost(mx, my);
  if (c == MRPB_COST_UNKNOWN) return -2.0;
  if (c == MRPB_COST_LETHAL) return -1.0;
  return c;
}

double lineCost(const mrpb::plugin::CostmapView& map, int x0, int y0, int x1, int y1) {
  double line = 0.0;
  for (plugin::LineIterator it(x0, y0, x1, y1); it.valid(); it.advance()) {
    const double c = pointCost(map, it.x(), it.y());
    if (c < 0.0) return c;
    line = std::max(line, c);
  }
  return line;
}

double footprintCost(const mrpb::plugin::CostmapView& map, double x, double y, double ct, double st,
                     double scale, std::span<const Point2> footprint) {
  int cx, cy;
  if (!map.worldToMap(x, y, cx, cy)) return -1.0;
  if (footprint.size() < 3) {
    const std::uint8_t c = map.cost(cx, cy);
    if (c == MRPB_COST_LETHAL || c == MRPB_COST_INSCRIBED || c == MRPB_COST_UNKNOWN) return -1.0;
    return c;
  }
  auto cellOf = [&](const Point2& p, int& mx, int& my) {
    const double px = scale * p.x, py = scale * p.y;
    return map.worldToMap(x + px * ct - py * st, y + px * st + py * ct, mx, my);
  };
  int first_x, first_y;
  if (!cellOf(footprint[0], first_x, first_y)) return -1.0;
  double cost = 0.0;
  int x0 = first_x, y0 = first_y;
  // Edges i -> i+1, then the closing edge last -> first.
  for (std::size_t i = 1; i <= footprint.size(); ++i) {
    int x1 = first_x, y1 = first_y;
    if (i < footprint.size() && !cellOf(footprint[i], x1, y1)) return -1.0;
    const double line = lineCost(map, x0, y0, x1, y1);
    if (line < 0.0) return -1.0;
    cost = std::max(cost, line);
    x0 = x1, y0 = y1;
  }
  return cost;
}

}  // namespace mrpb::dwa
