// Random obstacle fields for property tests: round and square pillars of 0.1-0.4 m and thin
// (one-cell) walls in a walled room, on 5 cm cells.
#pragma once

#include <cmath>
#include <random>

#include "mrpb/grid.hpp"
#include "synthetic_grids.hpp"

namespace mrpb::testing {

inline OccupancyGrid pillarField(unsigned seed, int pillars = 18, int walls = 4) {
  constexpr int kSize = 160;  // 8 x 8 m
  OccupancyGrid g = makeMap(kSize, kSize, 0.05, kOccupancyFree);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0.5, 7.5), size(0.1, 0.4), unit(0.0, 1.0);
  const auto fill = [&](auto inside) {
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x)
        if (inside(g.info.mapToWorldX(x), g.info.mapToWorldY(y))) g.at(x, y) = kOccupancyOccupied;
  };
  for (int k = 0; k < pillars; ++k) {
    const double cx = pos(rng), cy = pos(rng), h = size(rng) / 2;
    if (unit(rng) < 0.5)
      fill([&](double x, double y) { return std::hypot(x - cx, y - cy) < h; });
    else
      fill([&](double x, double y) { return std::abs(x - cx) < h && std::abs(y - cy) < h; });
  }
  for (int k = 0; k < walls; ++k) {
    const double x0 = pos(rng), y0 = pos(rng), angle = 3.14159 * unit(rng),
                 len = 1.0 + 2 * unit(rng);
    for (double s = 0.0; s < len; s += 0.02) {
      const int x = g.info.worldToMapX(x0 + s * std::cos(angle));
      const int y = g.info.worldToMapY(y0 + s * std::sin(angle));
      if (g.info.contains(x, y)) g.at(x, y) = kOccupancyOccupied;
    }
  }
  for (int i = 0; i < kSize; ++i)
    g.at(i, 0) = g.at(i, kSize - 1) = g.at(0, i) = g.at(kSize - 1, i) = kOccupancyOccupied;
  return g;
}

}  // namespace mrpb::testing
