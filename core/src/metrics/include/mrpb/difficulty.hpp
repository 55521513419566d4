// BARN's difficulty metrics of a world (Perille et al., 2020, "Benchmarking Metric Ground
// Navigation"), measured along a path through it: how close the obstacles come, how far one
// sees, how often free and blocked directions alternate, how narrow the narrowest way through
// each point is, and how winding the path is. docs/barn.md states the definitions.
#pragma once

#include <vector>

#include "mrpb/geometry.hpp"
#include "mrpb/surface_distance.hpp"

namespace mrpb {

struct Difficulty {
  double closest_obstacle = 0.0;          // m, mean clearance to the obstacle surface
  double average_visibility = 0.0;        // m, mean ray length over all directions (capped)
  double dispersion = 0.0;                // mean count of open/blocked changes around a circle
  double characteristic_dimension = 0.0;  // m, mean of the narrowest free extent over axes
  double tortuosity = 1.0;                // path length / distance between its ends
};

struct DifficultyDef {
  int rays = 32;                  // directions around each sample (an even number)
  double ray_cap = 3.0;           // m, visibility and extents stop here (BARN's world size)
  double dispersion_range = 1.0;  // m, a ray that reaches this far counts as open
  double step = 0.05;             // m between samples along the path
  // Only samples inside [x0, x1] x [y0, y1] count: the obstacle field, not the open ends.
  double x0 = -1e9, y0 = -1e9, x1 = 1e9, y1 = 1e9;
};

// Distance along a ray from p in direction `angle` to the obstacle surface, at most `cap`.
double rayLength(const SurfaceDistance& surface, Vec2 p, double angle, double cap);

// The five metrics along the polyline `path` (at least two points). Throws mrpb::Error when no
// sample lies in the region or the path's ends coincide.
Difficulty difficultyAlong(const SurfaceDistance& surface, const std::vector<Vec2>& path,
                           const DifficultyDef& def = {});

}  // namespace mrpb
