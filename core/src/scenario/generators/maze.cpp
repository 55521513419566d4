// A perfect maze (recursive backtracker): one path between any two cells, long and winding.
#include <cmath>

#include "layout.hpp"

namespace mrpb::generators {
namespace {

constexpr double kCorridor = 1.2;  // m, free width between walls
constexpr double kWall = 0.2;      // m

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
    const Vec2 n = centre(x, y);
    // Knock down the wall between the two cells.
    canvas.rect(std::min(c.x, n.x) - kCorridor / 2, std::min(c.y, n.y) - kCorridor / 2,
                std::max(c.x, n.x) + kCorridor / 2, std::max(c.y, n.y) + kCorridor / 2,
                kOccupancyFree);
    visited[static_cast<std::size_t>(y * nx + x)] = 1;
    stack.emplace_back(x, y);
  }
  Layout layout;
  layout.map = std::move(canvas.grid());
  layout.description = "Maze " + std::to_string(nx) + " x " + std::to_string(ny) + " cells, " +
                       "1.2 m corridors, " + std::to_string(static_cast<int>(std::round(w))) +
                       " x " + std::to_string(static_cast<int>(std::round(h))) + " m";
  // Corner to corner first: the longest kind of trip through the maze.
  const Vec2 a = centre(0, 0);
  const Vec2 b = centre(nx - 1, ny - 1);
  layout.test_hints.push_back({{a.x, a.y, 0.0}, {b.x, b.y, 0.0}});
  return layout;
}

}  // namespace mrpb::generators
