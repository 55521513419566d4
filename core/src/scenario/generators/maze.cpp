// A braided maze: a recursive backtracker's perfect maze with a share of its remaining inner
// walls knocked down, so that, as in MRPB's maze, there are loops and the way between two
// points is not the one long winding path of a perfect maze.
#include <cmath>

#include "layout.hpp"

namespace mrpb::generators {
namespace {

// MRPB's maze (maze.world): 0.15 m walls; the ridge widths of its 5 cm map are mostly 1.0-1.4 m.
constexpr double kCorridor = 1.3;  // m, free width between walls
constexpr double kWall = 0.15;     // m
constexpr double kBraid = 0.15;    // share of the perfect maze's inner walls knocked down

}  // namespace

Layout makeMaze(const GenerateDef& def, Rng& rng) {
  const double pitch = kCorridor + kWall;
  const int nx =
      std::max(2, static_cast<int>(((def.width > 0 ? def.width : 24.0) - kWall) / pitch));
  const int ny =
      std::max(2, static_cast<int>(((def.height > 0 ? def.height : 25.0) - kWall) / pitch));
  const double w = nx * pitch + kWall;
  const double h = ny * pitch + kWall;
  Canvas canvas(-w / 2, -h / 2, w / 2, h / 2, def.resolution, kOccupancyOccupied);
  auto centre = [&](int cx, int cy) {
    return Vec2{-w / 2 + kWall + (cx + 0.5) * kCorridor + cx * kWall,
                -h / 2 + kWall + (cy + 0.5) * kCorridor + cy * kWall};
  };
  // The free strip between two neighbouring cells' centres, and whether it is free already.
  auto openWall = [&](int ax, int ay, int bx, int by) {
    const Vec2 a = centre(ax, ay);
    const Vec2 b = centre(bx, by);
    canvas.rect(std::min(a.x, b.x) - kCorridor / 2, std::min(a.y, b.y) - kCorridor / 2,
                std::max(a.x, b.x) + kCorridor / 2, std::max(a.y, b.y) + kCorridor / 2,
                kOccupancyFree);
  };
  auto isOpen = [&](int ax, int ay, int bx, int by) {
    const Vec2 a = centre(ax, ay);
    const Vec2 b = centre(bx, by);
    const GridInfo& g = canvas.grid().info;
    return canvas.grid().at(g.worldToMapX(0.5 * (a.x + b.x)), g.worldToMapY(0.5 * (a.y + b.y))) ==
           kOccupancyFree;
  };
  std::vector<char> visited(static_cast<std::size_t>(nx * ny), 0);
  std::vector<std::pair<int, int>> stack{{0, 0}};
  visited[0] = 1;
  const int dirs[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  while (!stack.empty()) {
    const auto [cx, cy] = stack.back();
    const Vec2 c = centre(cx, cy);
    canvas.rect(c.x - kCorridor / 2, c.y - kCorridor / 2, c.x + kCorridor / 2, c.y + kCorridor / 2,
                kOccupancyFree);
    std::vector<int> open;
    for (int d = 0; d < 4; ++d) {
      const int x = cx + dirs[d][0];
      const int y = cy + dirs[d][1];
      if (x >= 0 && y >= 0 && x < nx && y < ny && !visited[static_cast<std::size_t>(y * nx + x)])
        open.push_back(d);
    }
    if (open.empty()) {
      stack.pop_back();
      continue;
    }
    const int d = open[static_cast<std::size_t>(rng.below(static_cast<int>(open.size())))];
    const int x = cx + dirs[d][0];
    const int y = cy + dirs[d][1];
    openWall(cx, cy, x, y);
    visited[static_cast<std::size_t>(y * nx + x)] = 1;
    stack.emplace_back(x, y);
  }
  // Loops: each wall between two neighbouring cells that still stands falls with kBraid.
  for (int cy = 0; cy < ny; ++cy) {
    for (int cx = 0; cx < nx; ++cx) {
      if (cx + 1 < nx && !isOpen(cx, cy, cx + 1, cy) && rng.chance(kBraid))
        openWall(cx, cy, cx + 1, cy);
      if (cy + 1 < ny && !isOpen(cx, cy, cx, cy + 1) && rng.chance(kBraid))
        openWall(cx, cy, cx, cy + 1);
    }
  }
  Layout layout;
  layout.map = std::move(canvas.grid());
  layout.description = "Maze " + std::to_string(nx) + " x " + std::to_string(ny) + " cells, " +
                       "1.3 m corridors with loops, " +
                       std::to_string(static_cast<int>(std::round(w))) + " x " +
                       std::to_string(static_cast<int>(std::round(h))) + " m";
  // Corner to corner first: the longest kind of trip through the maze.
  const Vec2 a = centre(0, 0);
  const Vec2 b = centre(nx - 1, ny - 1);
  layout.test_hints.push_back({{a.x, a.y, 0.0}, {b.x, b.y, 0.0}});
  return layout;
}

}  // namespace mrpb::generators
