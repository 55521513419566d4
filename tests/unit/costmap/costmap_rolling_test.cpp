// The rolling window: recentring on a world lattice, scrolling the obstacle layer, and the
// static map sampled at the window's cells.
#include <gtest/gtest.h>

#include <cmath>

#include "costmap_test_util.hpp"
#include "mrpb/costmap.hpp"

namespace mrpb {
namespace {

using testing::costAt;
using testing::kNoReturn;
using testing::makeMap;
using testing::oneBeam;

CostmapDef rollingObstacleOnly() {
  CostmapDef def = CostmapDef::local();
  def.static_layer = false;
  return def;
}

TEST(CostmapRolling, LocalPresetIsMrpbs) {
  const CostmapDef def = CostmapDef::local();
  EXPECT_TRUE(def.rolling_window);
  EXPECT_DOUBLE_EQ(def.width, 5.5);
  EXPECT_DOUBLE_EQ(def.resolution, 0.05);
  EXPECT_TRUE(def.static_layer && def.obstacle_layer && !def.inflation_layer);
  const LayeredCostmap c(rollingObstacleOnly(), nullptr);
  EXPECT_EQ(c.grid().info.width, 110);
  EXPECT_EQ(c.grid().info.height, 110);
}

TEST(CostmapRolling, WindowIsCentredOnTheRobotOnAWorldLattice) {
  LayeredCostmap c(rollingObstacleOnly(), nullptr);
  for (const Pose2& robot : {Pose2{0.0, 0.0, 0.0}, Pose2{10.013, -3.31, 1.0},
                             Pose2{-7.77, 12.4, -2.0}, Pose2{-7.70, 12.46, 0.0}}) {
    c.update(robot, nullptr);
    const GridInfo& info = c.grid().info;
    // costmap_2d centres (n - 0.5) cells on the robot and moves by whole cells.
    EXPECT_NEAR(info.origin_x, robot.x - 2.7375, 0.05 + 1e-9);
    EXPECT_NEAR(info.origin_y, robot.y - 2.7375, 0.05 + 1e-9);
    EXPECT_NEAR(info.origin_x / 0.05, std::round(info.origin_x / 0.05), 1e-6);
    EXPECT_NEAR(info.origin_y / 0.05, std::round(info.origin_y / 0.05), 1e-6);
  }
}

TEST(CostmapRolling, RecentringKeepsObstaclesAtTheirWorldPosition) {
  LayeredCostmap c(rollingObstacleOnly(), nullptr);
  const Pose2 start{0.01, 0.01, 0.0};
  const LaserScan scan = oneBeam(start, 0.0, 1.0f);  // return at (1.01, 0.01)
  c.update(start, &scan);
  ASSERT_EQ(costAt(c, 1.01, 0.01), kCostLethal);
  const int cell_before = c.grid().info.worldToMapX(1.01);

  c.update(Pose2{0.63, 0.32, 0.5}, nullptr);
  EXPECT_NE(c.grid().info.worldToMapX(1.01), cell_before);  // the window moved under it
  EXPECT_EQ(costAt(c, 1.01, 0.01), kCostLethal);
  EXPECT_EQ(costAt(c, 0.5, 0.01), kCostFree);  // the cleared ray moved with it
  EXPECT_EQ(costAt(c, 0.5, 0.5), kCostUnknown);

  c.update(Pose2{4.5, 0.0, 0.0}, nullptr);  // the obstacle leaves the window ...
  c.update(start, nullptr);                 // ... and is forgotten, as in costmap_2d
  EXPECT_EQ(costAt(c, 1.01, 0.01), kCostUnknown);
}

TEST(CostmapRolling, WindowSamplesTheStaticMapAtWorldPositions) {
  OccupancyGrid map = makeMap(200, 200, 0.05, kOccupancyFree, -5.0, -5.0);
  map.at(130, 110) = kOccupancyOccupied;  // world (1.525, 0.525)
  LayeredCostmap c(CostmapDef::local(), &map);
  c.update(Pose2{0.0, 0.0, 0.0}, nullptr);
  EXPECT_EQ(costAt(c, 1.525, 0.525), kCostLethal);
  EXPECT_EQ(costAt(c, 1.0, 0.5), kCostFree);
  c.update(Pose2{3.0, 0.2, 0.0}, nullptr);
  EXPECT_EQ(costAt(c, 1.525, 0.525), kCostLethal);
  c.update(Pose2{4.5, 0.0, 0.0}, nullptr);
  EXPECT_EQ(costAt(c, 6.0, 0.0), kCostUnknown);  // off the static map
  EXPECT_EQ(costAt(c, 4.9, 0.0), kCostFree);
}

TEST(CostmapRolling, CoarseStaticMapIsResampled) {
  OccupancyGrid map = makeMap(100, 100, 0.1, kOccupancyFree, -5.0, -5.0);
  map.at(60, 50) = kOccupancyOccupied;  // world x 1.0 .. 1.1, y 0.0 .. 0.1
  LayeredCostmap c(CostmapDef::local(), &map);
  c.update(Pose2{0.0, 0.0, 0.0}, nullptr);
  for (double x : {1.025, 1.075}) {
    for (double y : {0.025, 0.075}) EXPECT_EQ(costAt(c, x, y), kCostLethal) << x << ", " << y;
  }
  EXPECT_EQ(costAt(c, 0.975, 0.025), kCostFree);
  EXPECT_EQ(costAt(c, 1.125, 0.025), kCostFree);
}

TEST(CostmapRolling, ScanClearsUnknownStaticSpaceInTheWindow) {
  const OccupancyGrid map = makeMap(200, 200, 0.05, kOccupancyUnknown, -5.0, -5.0);
  LayeredCostmap c(CostmapDef::local(), &map);
  const Pose2 robot{0.01, 0.01, 0.0};
  const LaserScan scan = oneBeam(robot, 0.0, kNoReturn);
  c.update(robot, &scan);
  EXPECT_EQ(costAt(c, 2.0, 0.01), kCostFree);
  EXPECT_EQ(costAt(c, 2.0, 0.5), kCostUnknown);
  c.update(robot, nullptr);  // the obstacle layer remembers the cleared ray
  EXPECT_EQ(costAt(c, 2.0, 0.01), kCostFree);
}

}  // namespace
}  // namespace mrpb
