#include "mrpb/plugin/grid_walk.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <utility>
#include <vector>

namespace mrpb::plugin {
namespace {

using Cells = std::vector<std::pair<int, int>>;

Cells walk(int x0, int y0, int x1, int y1) {
  Cells cells;
  for (LineIterator it(x0, y0, x1, y1); it.valid(); it.advance())
    cells.emplace_back(it.x(), it.y());
  return cells;
}

// The error-term form of Bresenham's walk that TEB's feasibility check ran before it shared
// LineIterator.
Cells errorTermWalk(int x0, int y0, int x1, int y1) {
  Cells cells;
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  while (true) {
    cells.emplace_back(x0, y0);
    if (x0 == x1 && y0 == y1) return cells;
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x0 += sx;
    if (e2 <= dx) err += dx, y0 += sy;
  }
}

TEST(LineIterator, VisitsBothEndsOnePerMajorStep) {
  EXPECT_EQ(walk(0, 0, 5, 2), (Cells{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}}));
  EXPECT_EQ(walk(3, 3, 3, 3), (Cells{{3, 3}}));
  EXPECT_EQ(walk(2, 5, 2, 2), (Cells{{2, 5}, {2, 4}, {2, 3}, {2, 2}}));
}

TEST(LineIterator, StepsToAnEightNeighbourEachTime) {
  for (const auto& [x1, y1] : Cells{{7, -3}, {-4, -9}, {-6, 6}, {0, -5}}) {
    const Cells cells = walk(1, 1, x1, y1);
    ASSERT_EQ(cells.back(), std::make_pair(x1, y1));
    for (std::size_t i = 1; i < cells.size(); ++i) {
      EXPECT_LE(std::abs(cells[i].first - cells[i - 1].first), 1);
      EXPECT_LE(std::abs(cells[i].second - cells[i - 1].second), 1);
    }
  }
}

// Why TEB could take LineIterator without a trajectory changing: both forms visit the same
// cells in the same order for every offset in the window (checked to +-250 cells once; here +-40).
TEST(LineIterator, SameCellsAsTheErrorTermForm) {
  for (int x1 = -40; x1 <= 40; ++x1)
    for (int y1 = -40; y1 <= 40; ++y1)
      ASSERT_EQ(walk(3, -2, x1, y1), errorTermWalk(3, -2, x1, y1)) << x1 << ", " << y1;
}

}  // namespace
}  // namespace mrpb::plugin
