#include <gtest/gtest.h>

#include <cmath>

#include "mrpb/dwa/trajectory.hpp"

namespace mrpb::dwa {
namespace {

TEST(DwaRollout, StepCountFollowsTheGranularities) {
  Trajectory t;
  ASSERT_TRUE(rollout({0, 0, 0}, {0.5, 0, 0.4}, {}, t));
  EXPECT_EQ(t.poses.size(), 34u);  // ceil(max(0.5*1.7/0.025, 0.4*1.7/0.1)) = ceil(34)
  EXPECT_DOUBLE_EQ(t.time_delta, 0.05);
  ASSERT_TRUE(rollout({0, 0, 0}, {0.0, 0, 0.4}, {}, t));
  EXPECT_EQ(t.poses.size(), 7u);  // ceil(6.8)
  ASSERT_TRUE(rollout({0, 0, 0}, {0.55, 0, 1.0}, {}, t));
  EXPECT_EQ(t.poses.size(), 38u);  // ceil(37.4)
}

TEST(DwaRollout, StraightLineKeepsTheStartAndDropsTheLastIntegratedPose) {
  Trajectory t;
  ASSERT_TRUE(rollout({1, 2, 0}, {0.5, 0, 0}, {}, t));
  ASSERT_EQ(t.poses.size(), 34u);
  EXPECT_EQ(t.poses[0].x, 1.0);
  EXPECT_NEAR(t.poses[33].x, 1.0 + 0.5 * 0.05 * 33, 1e-12);  // 1.825, not 1.85
  EXPECT_NEAR(t.poses[33].y, 2.0, 1e-12);
}

TEST(DwaRollout, ArcIsEulerIntegrated) {
  Trajectory t;
  ASSERT_TRUE(rollout({0, 0, 0}, {0.5, 0, 0.4}, {}, t));
  EXPECT_NEAR(t.poses[1].x, 0.025, 1e-12);
  EXPECT_NEAR(t.poses[1].y, 0.0, 1e-12);
  EXPECT_NEAR(t.poses[1].theta, 0.02, 1e-12);
  EXPECT_NEAR(t.poses[2].x, 0.025 + 0.025 * std::cos(0.02), 1e-12);
  EXPECT_NEAR(t.poses[2].y, 0.025 * std::sin(0.02), 1e-12);
  // Close to the exact circle of radius v/omega = 1.25 after 1.65 s.
  EXPECT_NEAR(t.poses[33].theta, 0.66, 1e-12);
  EXPECT_NEAR(t.poses[33].x, 1.25 * std::sin(0.66), 0.01);
  EXPECT_NEAR(t.poses[33].y, 1.25 * (1 - std::cos(0.66)), 0.01);
}

TEST(DwaRollout, RejectsTooSlowTooFastAndStill) {
  Trajectory t;
  EXPECT_FALSE(rollout({0, 0, 0}, {0.05, 0, 0.2}, {}, t));
  EXPECT_TRUE(t.poses.empty());
  EXPECT_FALSE(rollout({0, 0, 0}, {0.0, 0, 0.0}, {}, t));
  EXPECT_FALSE(rollout({0, 0, 0}, {0.6, 0, 0.0}, {}, t));
  EXPECT_TRUE(rollout({0, 0, 0}, {0.05, 0, 0.5}, {}, t));  // rotation fast enough
  EXPECT_TRUE(rollout({0, 0, 0}, {0.15, 0, 0.0}, {}, t));  // translation fast enough
}

}  // namespace
}  // namespace mrpb::dwa
