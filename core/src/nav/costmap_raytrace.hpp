// costmap_2d's raytraceLine: a Bresenham walk over grid indices that visits the start cell,
// at most max_length further cells along the major axis (scaled by Euclidean length), and
// the cell where it stops. Header-only so the per-cell action inlines into the loop.
#pragma once

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdlib>

namespace mrpb::costmap {

template <class Action>
inline void bresenhamWalk(Action& at, int abs_da, int abs_db, int error_b, int offset_a,
                          int offset_b, int offset, int max_length) {
  const int end = std::min(max_length, abs_da);
  for (int i = 0; i < end; ++i) {
    at(offset);
    offset += offset_a;
    error_b += abs_db;
    if (error_b >= abs_da) {
      offset += offset_b;
      error_b -= abs_da;
    }
  }
  at(offset);
}

// Walks from cell (x0, y0) towards (x1, y1) of a grid size_x cells wide; max_length is in
// cells of Euclidean length. Both cells must lie in the grid.
template <class Action>
inline void raytraceLine(Action& at, int x0, int y0, int x1, int y1, int size_x,
                         int max_length = INT_MAX) {
  const int dx = x1 - x0;
  const int dy = y1 - y0;
  const int abs_dx = std::abs(dx);
  const int abs_dy = std::abs(dy);
  const int offset_dx = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
  const int offset_dy = (dy > 0 ? 1 : (dy < 0 ? -1 : 0)) * size_x;
  const int offset = y0 * size_x + x0;
  // Only a ray longer than max_length needs the scale (exact integer squares, so the test
  // agrees with hypot); this keeps a square root and a division off most rays.
  const double dist_sq = static_cast<double>(dx) * dx + static_cast<double>(dy) * dy;
  const double max_sq = static_cast<double>(max_length) * max_length;
  const double scale = dist_sq <= max_sq ? 1.0 : max_length / std::sqrt(dist_sq);
  if (abs_dx >= abs_dy) {
    bresenhamWalk(at, abs_dx, abs_dy, abs_dx / 2, offset_dx, offset_dy, offset,
                  static_cast<int>(scale * abs_dx));
  } else {
    bresenhamWalk(at, abs_dy, abs_dx, abs_dy / 2, offset_dy, offset_dx, offset,
                  static_cast<int>(scale * abs_dy));
  }
}

}  // namespace mrpb::costmap
