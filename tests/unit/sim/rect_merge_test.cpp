#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <vector>

#include "mrpb/map_io.hpp"
#include "mrpb/obstacle_cells.hpp"
#include "mrpb_test_data.hpp"
#include "test_grids.hpp"

namespace mrpb {
namespace {

// Every obstacle cell lies in exactly one rectangle and no other cell lies in any.
void expectExactPartition(const OccupancyGrid& grid, const std::vector<CellRect>& rects) {
  std::vector<int> cover(grid.info.size(), 0);
  for (const CellRect& r : rects) {
    ASSERT_GE(r.width, 1);
    ASSERT_GE(r.height, 1);
    ASSERT_TRUE(grid.info.contains(r.x, r.y));
    ASSERT_TRUE(grid.info.contains(r.x + r.width - 1, r.y + r.height - 1));
    for (int y = r.y; y < r.y + r.height; ++y) {
      for (int x = r.x; x < r.x + r.width; ++x) ++cover[grid.info.index(x, y)];
    }
  }
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < cover.size(); ++i) {
    wrong += cover[i] != (isObstacleCell(grid.data[i]) ? 1 : 0);
  }
  EXPECT_EQ(wrong, 0u);
}

TEST(MergeObstacleCells, LShapeIsTwoRectangles) {
  OccupancyGrid g = testing::makeMap(5, 4, 0.1, kOccupancyFree);
  for (int x = 1; x <= 3; ++x) g.at(x, 1) = kOccupancyOccupied;
  for (int y = 2; y <= 3; ++y) g.at(1, y) = kOccupancyOccupied;
  const auto rects = mergeObstacleCells(g);
  ASSERT_EQ(rects.size(), 2u);
  EXPECT_EQ(rects[0].x, 1);
  EXPECT_EQ(rects[0].y, 1);
  EXPECT_EQ(rects[0].width, 3);
  EXPECT_EQ(rects[0].height, 1);
  EXPECT_EQ(rects[1].x, 1);
  EXPECT_EQ(rects[1].y, 2);
  EXPECT_EQ(rects[1].width, 1);
  EXPECT_EQ(rects[1].height, 2);
}

TEST(MergeObstacleCells, SolidBlockIsOneRectangle) {
  OccupancyGrid g = testing::makeMap(6, 6, 0.1, kOccupancyFree);
  for (int y = 2; y < 5; ++y) {
    for (int x = 1; x < 5; ++x) g.at(x, y) = kOccupancyOccupied;
  }
  EXPECT_EQ(mergeObstacleCells(g).size(), 1u);
}

TEST(MergeObstacleCells, RandomGridsArePartitionedExactly) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const double density = 0.05 * (seed % 10) + 0.02;
    const OccupancyGrid g = testing::randomGrid(37, 29, 0.05, density, seed);
    expectExactPartition(g, mergeObstacleCells(g));
  }
}

TEST(MergeObstacleCells, MrpbMapsArePartitionedExactly) {
  MRPB_REQUIRE_DATA(data);
  for (const auto& entry : std::filesystem::directory_iterator(data / "maps")) {
    const OccupancyGrid g = loadMap(entry.path() / "map.yaml");
    const auto rects = mergeObstacleCells(g);
    std::size_t cells = 0;
    for (auto c : g.data) cells += isObstacleCell(c);
    std::cout << entry.path().filename().string() << ": " << cells << " obstacle cells -> "
              << rects.size() << " rectangles\n";
    expectExactPartition(g, rects);
  }
}

}  // namespace
}  // namespace mrpb
