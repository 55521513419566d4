// Costmap obstacle extraction and TEB's obstacle-to-pose association.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "mrpb/teb/obstacles.hpp"

namespace mrpb::teb {
namespace {

TEST(CostmapObstacles, TakesLethalCellCentresAndSkipsFarCellsBehind) {
  std::vector<std::uint8_t> cells(100, MRPB_COST_FREE);
  cells[5 * 10 + 5] = MRPB_COST_LETHAL;   // ahead of the robot
  cells[5 * 10 + 0] = MRPB_COST_LETHAL;   // 0.2 m behind it
  cells[3 * 10 + 7] = MRPB_COST_UNKNOWN;  // not an obstacle
  cells[9 * 10 + 9] = MRPB_COST_LETHAL;   // outside TEB's loop bound (last row and column)
  const mrpb_costmap_view map{sizeof(mrpb_costmap_view), 10, 10, 0.1, 0.0, 0.0, cells.data()};
  const Pose2 robot{0.25, 0.55, 0.0};
  std::vector<Vec2> all = costmapObstacles(map, robot, 1.5);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_NEAR(all[0].x, 0.05, 1e-12);
  EXPECT_NEAR(all[1].x, 0.55, 1e-12);
  EXPECT_NEAR(all[1].y, 0.55, 1e-12);
  std::vector<Vec2> ahead = costmapObstacles(map, robot, 0.1);
  ASSERT_EQ(ahead.size(), 1u);
  EXPECT_NEAR(ahead[0].x, 0.55, 1e-12);
}

TEST(Association, ForcesCloseObstaclesAndKeepsTheNearestOnEachSide) {
  Band band;
  band.poses = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  band.dts = {0.3, 0.3};
  const std::vector<Vec2> obs{
      {1.0, 0.3},   // 0: left, 0.3 m < 0.6 m: forced
      {1.0, 0.9},   // 1: left, nearest unforced on the left
      {1.0, 1.5},   // 2: left, farther
      {1.0, -1.2},  // 3: right, the only one
      {1.0, -2.5},  // 4: beyond the 2 m cutoff
      {1.2, -0.5},  // 5: right, forced (0.54 m)
  };
  const std::vector<ObstacleLink> links = associateObstacles(band, obs, {0.4, 1.5, 5.0});
  std::vector<int> ids;
  for (const ObstacleLink& l : links) {
    EXPECT_EQ(l.pose, 1);  // only interior poses
    ids.push_back(l.obstacle);
  }
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<int>{0, 1, 3, 5}));
}

TEST(Association, SideFollowsThePoseHeading) {
  Band band;
  band.poses = {{0, 0, 0}, {1, 0, M_PI}, {2, 0, 0}};  // the middle pose faces -x
  band.dts = {0.3, 0.3};
  const std::vector<Vec2> obs{{1.0, 1.0}, {1.0, 1.2}, {1.0, -1.1}, {1.0, -1.3}};
  const std::vector<ObstacleLink> links = associateObstacles(band, obs, {0.4, 1.5, 5.0});
  std::vector<int> ids;
  for (const ObstacleLink& l : links) ids.push_back(l.obstacle);
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<int>{0, 2}));
}

}  // namespace
}  // namespace mrpb::teb
