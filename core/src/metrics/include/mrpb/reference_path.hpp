// The yardstick of path-length ratio, SPL and the BARN score: the shortest collision-free path
// of the robot's disc on the ground truth, from the start to the goal region.
//
// The free space of a disc of radius r among the obstacle squares is bounded by straight offsets
// of the squares' edges and arcs of radius r around their convex corners, so a shortest path is
// straight segments tangent to such arcs, joined by them (a taut string). It is found in two
// steps:
//  1. A* over the cells whose centre keeps r from the surface (8-connected, no corner cutting),
//     pulled straight where the cells allow, gives a route and with it a corridor;
//  2. Dijkstra over the tangent graph of the convex corners in that corridor: every common
//     tangent of two corner circles that touches each within the corner's own quarter and keeps
//     r from the surface, and the arcs between tangents on one circle.
// The length is exact for the corridor (up to rounding); only a shorter way around obstacles
// far from the route, which A* would have had to miss by more than its grid error, escapes it.
// docs/metrics.md states the definition; tests/unit/metrics/reference_path_test.cpp checks it
// against hand-computed cases.
#pragma once

#include <string>
#include <vector>

#include "mrpb/distance_field.hpp"
#include "mrpb/geometry.hpp"
#include "mrpb/planner.h"
#include "mrpb/surface_distance.hpp"

namespace mrpb {

struct ReferencePathDef {
  double radius = MRPB_PAPER_ROBOT_RADIUS;  // m, of the robot's disc
  double goal_tolerance = 0.2;  // m, the goal region is the disc of this radius around the goal
};

struct ReferencePath {
  // m, start to the first point within goal_tolerance of the goal; NaN when there is none.
  double length = 0.0;
  double length_to_goal = 0.0;  // m, start to the goal itself
  std::vector<Vec2> points;     // the path to the goal, arcs sampled every 0.01 rad
  std::string failure;          // why there is no path (length NaN), in words
};

// `centres`, when given, is the DistanceField of the grid `surface` was made from: it only speeds
// up the cell route (the same path and length with or without it).
ReferencePath shortestDiscPath(const SurfaceDistance& surface, Vec2 start, Vec2 goal,
                               const ReferencePathDef& def = {},
                               const DistanceField* centres = nullptr);

}  // namespace mrpb
