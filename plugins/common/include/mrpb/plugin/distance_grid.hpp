// The distance from every cell of a borrowed costmap to the nearest lethal cell, for planners
// that need clearance: mrpb's local costmap, as MRPB's, has no inflation layer. Exact Euclidean
// distance between cell centres (Felzenszwalb and Huttenlocher's separable transform), in
// metres. Header-only; links nothing.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "mrpb/planner.h"

namespace mrpb::plugin {

class DistanceGrid {
 public:
  // Recomputes the distances of `map`, reusing the storage of the previous call.
  void compute(const mrpb_costmap_view& map) {
    width_ = static_cast<int>(map.width);
    height_ = static_cast<int>(map.height);
    resolution_ = map.resolution;
    origin_x_ = map.origin_x;
    origin_y_ = map.origin_y;
    const std::size_t n = static_cast<std::size_t>(width_) * height_;
    squared_.assign(n, kFar);
    distance_.resize(n);
    if (n == 0) return;
    for (std::size_t i = 0; i < n; ++i)
      if (map.data[i] == MRPB_COST_LETHAL) squared_[i] = 0.0f;
    transformColumns();
    transformRows();
    for (std::size_t i = 0; i < n; ++i)
      distance_[i] = static_cast<float>(std::sqrt(squared_[i]) * resolution_);
  }

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  double originX() const { return origin_x_; }
  double originY() const { return origin_y_; }

  // The cell index of a world point, or -1 off the map (floor, as costmap_2d's worldToMap).
  int index(double wx, double wy) const {
    const double fx = std::floor((wx - origin_x_) / resolution_);
    const double fy = std::floor((wy - origin_y_) / resolution_);
    if (!(fx >= 0.0 && fy >= 0.0 && fx < width_ && fy < height_)) return -1;
    return static_cast<int>(fy) * width_ + static_cast<int>(fx);
  }
  // Metres from cell `i`'s centre to the nearest lethal cell's centre; 1e18 cells when the map
  // has none.
  float distance(int i) const { return distance_[static_cast<std::size_t>(i)]; }
  const std::vector<float>& distances() const { return distance_; }

 private:
  // Squared cells, large enough that no real distance reaches it and small enough that adding
  // the square of a map's extent never overflows a float.
  static constexpr float kFar = 1e36f;

  // One pass of the 1-D squared distance transform over `count` values `stride` apart.
  void transformLine(std::size_t first, int count, std::size_t stride) {
    line_.resize(static_cast<std::size_t>(count));
    for (int q = 0; q < count; ++q) line_[q] = squared_[first + q * stride];
    hull_.resize(static_cast<std::size_t>(count));
    bounds_.resize(static_cast<std::size_t>(count) + 1);
    int k = 0;
    hull_[0] = 0;
    bounds_[0] = -std::numeric_limits<float>::infinity();
    bounds_[1] = std::numeric_limits<float>::infinity();
    for (int q = 1; q < count; ++q) {
      float s = intersection(q, hull_[k]);
      while (s <= bounds_[k]) s = intersection(q, hull_[--k]);
      ++k;
      hull_[k] = q;
      bounds_[k] = s;
      bounds_[k + 1] = std::numeric_limits<float>::infinity();
    }
    k = 0;
    for (int q = 0; q < count; ++q) {
      while (bounds_[k + 1] < static_cast<float>(q)) ++k;
      const float d = static_cast<float>(q - hull_[k]);
      squared_[first + q * stride] = d * d + line_[hull_[k]];
    }
  }
  // Where the parabolas rooted at q and p (q > p) meet.
  float intersection(int q, int p) const {
    const float fq = line_[q] + static_cast<float>(q) * q;
    const float fp = line_[p] + static_cast<float>(p) * p;
    return (fq - fp) / (2.0f * static_cast<float>(q - p));
  }
  void transformColumns() {
    for (int x = 0; x < width_; ++x) transformLine(x, height_, width_);
  }
  void transformRows() {
    for (int y = 0; y < height_; ++y)
      transformLine(static_cast<std::size_t>(y) * width_, width_, 1);
  }

  int width_ = 0, height_ = 0;
  double resolution_ = 1.0, origin_x_ = 0.0, origin_y_ = 0.0;
  std::vector<float> squared_, distance_, line_, bounds_;
  std::vector<int> hull_;
};

}  // namespace mrpb::plugin
