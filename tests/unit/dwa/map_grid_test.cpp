#include <gtest/gtest.h>

#include "mrpb/dwa/local_plan.hpp"
#include "mrpb/dwa/map_grid.hpp"
#include "test_scene.hpp"

namespace mrpb::dwa {
namespace {

using testing::TestMap;

TEST(DwaMapGrid, DensifyInsertsPointsAtMostOneResolutionApart) {
  std::vector<mrpb_pose2> out;
  const std::vector<mrpb_pose2> plan{{0, 0, 0}, {1, 0, 0.5}, {1.1, 0, 0.7}};
  densifyPlan(plan, 0.3, out);
  ASSERT_EQ(out.size(), 6u);  // ceil(1/0.3) = 4 steps: 3 inserted; 0.1 apart: none
  EXPECT_DOUBLE_EQ(out[1].x, 0.25);
  EXPECT_DOUBLE_EQ(out[3].x, 0.75);
  EXPECT_EQ(out[1].theta, 0.5);
  EXPECT_EQ(out[5].x, 1.1);
}

TEST(DwaMapGrid, PathDistanceIsBreadthFirstFromEveryPlanCell) {
  TestMap map(10, 10, 1.0);
  plugin::CostmapView view(map.view());
  MapGrid grid;
  grid.setTargetCells(view, testing::straightPlan(0.5, 5.5, 9.5, 5.5, 1.0));
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) EXPECT_EQ(grid.at(x, y), std::abs(y - 5)) << x << "," << y;
}

TEST(DwaMapGrid, GoalDistanceGoesAroundObstaclesAndMarksThem) {
  TestMap map(10, 10, 1.0);
  for (int y = 0; y <= 7; ++y) map.set(5, y, MRPB_COST_LETHAL);
  map.set(9, 9, MRPB_COST_UNKNOWN);
  // An enclosed cell at (8, 0): (7, 0), (8, 1), (9, 0) are inscribed.
  map.set(7, 0, MRPB_COST_INSCRIBED);
  map.set(8, 1, MRPB_COST_INSCRIBED);
  map.set(9, 0, MRPB_COST_INSCRIBED);
  plugin::CostmapView view(map.view());
  MapGrid grid;
  // The local goal is the last plan cell: (4, 0).
  grid.setLocalGoal(view, testing::straightPlan(0.5, 0.5, 4.5, 0.5, 1.0));
  EXPECT_EQ(grid.at(4, 0), 0.0);
  EXPECT_EQ(grid.at(0, 0), 4.0);
  EXPECT_EQ(grid.at(6, 0), 18.0);  // up to row 8, across, and down again
  EXPECT_EQ(grid.at(6, 8), 10.0);
  EXPECT_EQ(grid.at(5, 3), grid.obstacleCosts());
  EXPECT_EQ(grid.obstacleCosts(), 100.0);
  EXPECT_EQ(grid.at(9, 9), 100.0);
  EXPECT_EQ(grid.at(7, 0), 100.0);
  EXPECT_EQ(grid.at(8, 0), grid.unreachableCellCosts());
  EXPECT_EQ(grid.unreachableCellCosts(), 101.0);
}

TEST(DwaMapGrid, SeedsStopWhereThePlanLeavesTheMapAndSkipUnknown) {
  TestMap map(10, 10, 1.0);
  map.set(0, 0, MRPB_COST_UNKNOWN);
  plugin::CostmapView view(map.view());
  // In at (0, 0) (unknown: skipped), (1..9, 0), out beyond x = 10, back in at (9, 5).
  std::vector<mrpb_pose2> plan = testing::straightPlan(0.5, 0.5, 12.5, 0.5, 1.0);
  plan.push_back({9.5, 5.5, 0.0});
  MapGrid grid;
  grid.setLocalGoal(view, plan);
  EXPECT_EQ(grid.at(9, 0), 0.0);
  EXPECT_EQ(grid.at(9, 5), 5.0);
  grid.setTargetCells(view, plan);
  EXPECT_EQ(grid.at(1, 0), 0.0);
  EXPECT_EQ(grid.at(0, 0), 100.0);  // unknown, next to a seed
  EXPECT_EQ(grid.at(9, 5), 5.0);
}

TEST(DwaMapGrid, NoSeedLeavesEverythingUnreachable) {
  TestMap map(10, 10, 1.0);
  plugin::CostmapView view(map.view());
  MapGrid grid;
  grid.setTargetCells(view, testing::straightPlan(20, 20, 30, 20, 1.0));
  EXPECT_FALSE(grid.seeded());
  EXPECT_EQ(grid.at(3, 3), grid.unreachableCellCosts());
}

TEST(DwaLocalPlan, CutsToHalfTheWindowKeepingTheFirstPoseBeyond) {
  TestMap map(110, 110, 0.05, -2.75, -2.75);  // 5.5 m: threshold 2.75 m
  plugin::CostmapView view(map.view());
  std::vector<mrpb_pose2> out;
  cutPlanToWindow(testing::straightPlan(-5, 0, 5, 0, 0.5), {0, 0, 0}, view, out);
  ASSERT_EQ(out.size(), 12u);
  EXPECT_DOUBLE_EQ(out.front().x, -2.5);
  EXPECT_DOUBLE_EQ(out.back().x, 3.0);
}

}  // namespace
}  // namespace mrpb::dwa
