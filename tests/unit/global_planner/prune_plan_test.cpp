#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mrpb/global_planner.hpp"

namespace mrpb {
namespace {

std::vector<Pose2> line(int n, double step) {
  std::vector<Pose2> plan;
  for (int i = 0; i < n; ++i) plan.push_back({i * step, 0.0, 0.0});
  return plan;
}

TEST(PrunePlan, StartsAtTheNearestPose) {
  const std::vector<Pose2> plan = line(20, 0.1);
  const std::vector<Pose2> pruned = prunePlan(plan, {0.52, 0.3, 0.0});
  ASSERT_EQ(pruned.size(), 15u);
  EXPECT_DOUBLE_EQ(pruned.front().x, 0.5);
  EXPECT_DOUBLE_EQ(pruned.back().x, plan.back().x);
  // Beyond the end: the last pose stays.
  EXPECT_EQ(prunePlan(plan, {9.0, 0.0, 0.0}).size(), 1u);
  // Equally near poses: the first wins.
  EXPECT_EQ(prunePlan(plan, {0.15, 0.0, 0.0}).size(), 19u);
  EXPECT_TRUE(prunePlan({}, {0.0, 0.0, 0.0}).empty());
}

// A U-turn: out along y = 0, back along y = 0.3. From near the start of the return leg's end,
// a short search keeps the robot on the outward leg.
TEST(PrunePlan, SearchLengthKeepsAUTurnWhole) {
  std::vector<Pose2> plan = line(21, 0.1);
  for (int i = 20; i >= 0; --i) plan.push_back({i * 0.1, 0.3, 0.0});
  const Pose2 robot{0.1, 0.16, 0.0};  // nearer to the return leg's pose (0.1, 0.3)
  EXPECT_EQ(prunePlan(plan, robot).front().y, 0.3);
  const std::vector<Pose2> pruned = prunePlan(plan, robot, 1.0);
  EXPECT_EQ(pruned.front().y, 0.0);
  EXPECT_DOUBLE_EQ(pruned.front().x, 0.1);
}

}  // namespace
}  // namespace mrpb
