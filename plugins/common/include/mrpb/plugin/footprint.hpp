// The robot's circular footprint as costmap_2d makes it from a radius: a 16-gon with a vertex at
// angle 0 (makeFootprintFromRadius). The host's costmap, DWA's footprint cost and TEB's
// feasibility check all build this one polygon, so they agree on what touches an obstacle.
// Header-only: the host includes it too, and it links nothing.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

namespace mrpb::plugin {

inline constexpr int kCircleFootprintVertices = 16;

// The angle of vertex k, turned by `yaw`. The sum is formed as TEB's check forms it (yaw first);
// with yaw 0 it is exactly costmap_2d's k * 2 pi / 16.
inline double circleFootprintAngle(int k, double yaw = 0.0) {
  return yaw + k * 2.0 * std::numbers::pi / kCircleFootprintVertices;
}

// costmap_2d's inscribed radius of the 16-gon of circumradius `radius` (the edge midpoints).
inline double circleFootprintInscribedRadius(double radius) {
  return radius * std::cos(std::numbers::pi / kCircleFootprintVertices);
}

// makeFootprintFromRadius followed by padFootprint, which moves each coordinate `padding` away
// from zero by its sign (a coordinate of exactly zero stays). Point is any {x, y} aggregate.
template <class Point>
std::vector<Point> paddedCircleFootprint(double radius, double padding) {
  const auto sign0 = [](double v) { return v < 0.0 ? -1.0 : (v > 0.0 ? 1.0 : 0.0); };
  std::vector<Point> polygon;
  polygon.reserve(kCircleFootprintVertices);
  for (int k = 0; k < kCircleFootprintVertices; ++k) {
    const double a = circleFootprintAngle(k);
    const double x = radius * std::cos(a);
    const double y = radius * std::sin(a);
    polygon.push_back(Point{x + sign0(x) * padding, y + sign0(y) * padding});
  }
  return polygon;
}

}  // namespace mrpb::plugin
