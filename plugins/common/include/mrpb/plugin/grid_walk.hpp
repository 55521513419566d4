// The integer Bresenham walk between two cells, both ends included, in costmap_2d's LineIterator
// form: DWA's footprint cost and TEB's feasibility check rasterise the footprint's edges with it.
// Header-only so that the per-cell work inlines into the loop.
#pragma once

#include <cstdlib>

namespace mrpb::plugin {

class LineIterator {
 public:
  LineIterator(int x0, int y0, int x1, int y1) : x_(x0), y_(y0) {
    const int dx = std::abs(x1 - x0), dy = std::abs(y1 - y0);
    const int sx = x1 >= x0 ? 1 : -1, sy = y1 >= y0 ? 1 : -1;
    // Along the major axis the walk steps every pixel; along the minor one when the error
    // numerator overflows.
    if (dx >= dy) {
      major_x_ = sx, minor_y_ = sy;
      den_ = dx, num_ = dx / 2, add_ = dy, pixels_ = dx;
    } else {
      major_y_ = sy, minor_x_ = sx;
      den_ = dy, num_ = dy / 2, add_ = dx, pixels_ = dy;
    }
  }

  bool valid() const { return cur_ <= pixels_; }
  int x() const { return x_; }
  int y() const { return y_; }
  void advance() {
    num_ += add_;
    if (num_ >= den_) {
      num_ -= den_;
      x_ += minor_x_;
      y_ += minor_y_;
    }
    x_ += major_x_;
    y_ += major_y_;
    ++cur_;
  }

 private:
  int x_, y_;
  int major_x_ = 0, major_y_ = 0, minor_x_ = 0, minor_y_ = 0;
  int den_ = 0, num_ = 0, add_ = 0, pixels_ = 0, cur_ = 0;
};

}  // namespace mrpb::plugin
