// Each critic on hand-made rollouts, against its cost worked out by hand.
#include <gtest/gtest.h>

#include "batch_scene.hpp"
#include "mrpb/mppi/critic_manager.hpp"
#include "mrpb/mppi/params.hpp"

namespace mrpb::mppi {
namespace {

using testing::kDt;
using testing::Scene;

constexpr int kSteps = 20;

class Critics : public ::testing::Test {
 protected:
  void SetUp() override {
    scene.inflate();
    scene.straightPath(0.0, 3.0);
  }
  // The costs `name` adds to `r` at the default parameters.
  Eigen::ArrayXf costsOf(const char* name, const Rollouts& r, const mrpb_pose2& pose = {},
                         const mrpb_pose2& goal = {10.0, 0.0, 0.0}) {
    CriticData data = scene.data(r, pose, goal);
    makeCritic(name, params)->score(data);
    fail = data.fail;
    return scene.costs;
  }

  Scene scene;
  Params params;
  bool fail = false;
};

TEST_F(Critics, ConstraintChargesSpeedBeyondTheLimits) {
  Rollouts r = testing::restingRollouts(3, kSteps);
  r.vx.row(0).setConstant(0.65f);   // 0.1 over max_vx
  r.vx.row(1).setConstant(-0.25f);  // 0.05 under min_vx
  r.vx.row(2).setConstant(0.5f);
  const Eigen::ArrayXf c = costsOf("constraint", r);
  EXPECT_NEAR(c[0], 4.0 * 0.1 * kDt * kSteps, 1e-5);
  EXPECT_NEAR(c[1], 4.0 * 0.05 * kDt * kSteps, 1e-5);
  EXPECT_FLOAT_EQ(c[2], 0.0f);
}

TEST_F(Critics, CostSeesCollisionsUnknownSpaceAndInflation) {
  scene.cells.set(60, 40, MRPB_COST_LETHAL);   // (2.05, 0.05)
  scene.cells.set(45, 60, MRPB_COST_UNKNOWN);  // (0.55, 2.05)
  scene.inflate();
  Rollouts r = testing::restingRollouts(4, kSteps);
  testing::straightRollout(r, 0, 0.0f, 2.5f, 0.05f);  // through the obstacle
  testing::straightRollout(r, 1, 0.0f, 2.0f, -3.0f);  // far from everything
  testing::straightRollout(r, 2, 0.5f, 0.6f, 2.05f);  // on the unknown cell
  testing::straightRollout(r, 3, 1.5f, 1.6f, 0.05f);  // 0.4 m from the obstacle
  const Eigen::ArrayXf c = costsOf("cost", r);
  const float scale = 3.81f / 254.0f / 10.0f;  // 10 of the 20 points are read
  EXPECT_FLOAT_EQ(c[0], 1e6f * scale);
  EXPECT_FLOAT_EQ(c[1], 0.0f);
  // Points 1, 3, ... 19 of the third rollout lie on x in [0.505, 0.6]: those on the cell.
  int on_cell = 0;
  for (int j = 0; j < kSteps; j += 2) on_cell += r.x(2, j) >= 0.5f && r.x(2, j) < 0.6f;
  EXPECT_FLOAT_EQ(c[2], on_cell * 300.0f * scale);
  const float inflated = static_cast<float>(inflatedCost(0.45, scene.map.inflation()));
  EXPECT_GT(c[3], 0.0f);
  EXPECT_LE(c[3], inflated * scale * 10.0f);
  EXPECT_FALSE(fail);
}

TEST_F(Critics, CostFailsWhenEveryRolloutCollides) {
  for (int my = 0; my < 80; ++my) scene.cells.set(45, my, MRPB_COST_LETHAL);  // a wall at x 0.5
  scene.inflate();
  Rollouts r = testing::restingRollouts(2, kSteps);
  testing::straightRollout(r, 0, 0.0f, 1.0f, 0.0f);
  testing::straightRollout(r, 1, 0.0f, 1.0f, 1.0f);
  costsOf("cost", r);
  EXPECT_TRUE(fail);
}

TEST_F(Critics, ObstaclesRepelsAndChargesCollisions) {
  scene.cells.set(60, 40, MRPB_COST_LETHAL);  // (2.05, 0.05)
  scene.inflate();
  Rollouts r = testing::restingRollouts(3, kSteps);
  testing::straightRollout(r, 0, 0.0f, 2.5f, 0.05f);    // through it
  testing::straightRollout(r, 1, 0.0f, 1.0f, -3.0f);    // far away
  testing::straightRollout(r, 2, 1.95f, 2.15f, 0.35f);  // passing 0.3 m from its centre
  const Eigen::ArrayXf c = costsOf("obstacles", r);
  EXPECT_GE(c[0], 20.0f * 1e5f);
  EXPECT_FLOAT_EQ(c[1], 0.0f);  // the batch's least repelled: no cost
  // Every point 0.3 m from the obstacle: clearance 0.13, repelled by 0.55 - 0.13 each.
  EXPECT_NEAR(c[2], 1.5f * (0.55f - 0.13f), 0.03f);
  EXPECT_FALSE(fail);
}

TEST_F(Critics, GoalIsTheMeanDistanceToTheGoalOnceItIsNear) {
  Rollouts r = testing::restingRollouts(1, kSteps);
  testing::straightRollout(r, 0, 0.0f, 1.0f, 0.5f);  // 0.5 m beside a goal line
  scene.straightPath(0.0, 1.0);                      // 1 m of path left: below 1.4
  Eigen::ArrayXf c = costsOf("goal", r, {}, {0.5, 0.0, 0.0});
  float mean = 0.0f;
  for (int j = 0; j < kSteps; ++j) mean += std::hypot(r.x(0, j) - 0.5f, 0.5f) / kSteps;
  EXPECT_NEAR(c[0], params.goal_weight * mean, 1e-5);
  scene.straightPath(0.0, 3.0);  // 3 m left: not yet
  EXPECT_FLOAT_EQ(costsOf("goal", r)[0], 0.0f);
}

TEST_F(Critics, GoalAngleIsTheMeanHeadingError) {
  Rollouts r = testing::restingRollouts(1, kSteps);
  r.yaw.setConstant(3.0f);
  scene.straightPath(0.0, 0.3);
  // The error wraps: 3.0 against -3.0 is 0.283 rad, not 6.
  const float error = 2.0f * 3.14159265f - 6.0f;
  EXPECT_NEAR(costsOf("goal_angle", r, {}, {0.3, 0.0, -3.0})[0], 3.0f * error, 1e-4);
}

TEST_F(Critics, PathAlignIsTheMeanOffsetFromThePath) {
  Rollouts r = testing::restingRollouts(2, 56);
  testing::straightRollout(r, 0, 0.0f, 1.375f, 0.0f);  // on the path
  testing::straightRollout(r, 1, 0.0f, 1.375f, 0.1f);  // 0.1 m beside it
  const Eigen::ArrayXf c = costsOf("path_align", r);
  EXPECT_NEAR(c[0], 0.0f, 1e-4);
  EXPECT_NEAR(c[1], 10.0f * 0.1f, 1e-4);
}

TEST_F(Critics, PathAlignStandsAsideBeforeTheRolloutsReachFar) {
  Rollouts r = testing::restingRollouts(1, kSteps);
  testing::straightRollout(r, 0, 0.0f, 0.5f, 0.1f);  // reaches path point 10 only
  EXPECT_FLOAT_EQ(costsOf("path_align", r)[0], 0.0f);
}

TEST_F(Critics, PathFollowPullsTheEndToAPointPastTheFurthestReached) {
  Rollouts r = testing::restingRollouts(2, kSteps);
  testing::straightRollout(r, 0, 0.0f, 1.0f, 0.0f);  // reaches path point 20
  testing::straightRollout(r, 1, 0.0f, 0.5f, 0.0f);
  const Eigen::ArrayXf c = costsOf("path_follow", r);
  // The target is point 26, at 1.3 m.
  EXPECT_NEAR(c[0], 5.0f * 0.3f, 1e-4);
  EXPECT_NEAR(c[1], 5.0f * 0.8f, 1e-4);
}

TEST_F(Critics, PathAngleTurnsTowardThePathWhenItLiesBehind) {
  Rollouts r = testing::restingRollouts(2, kSteps);
  r.yaw.row(0).setConstant(3.14159265f);  // the robot and rollout 0 face away from the path
  r.yaw.row(1).setConstant(0.0f);         // rollout 1 has turned toward it
  const mrpb_pose2 facing_back{0.0, 0.0, 3.14159265};
  const Eigen::ArrayXf c = costsOf("path_angle", r, facing_back);
  EXPECT_NEAR(c[0], 2.2f * 3.14159265f, 1e-4);
  EXPECT_NEAR(c[1], 0.0f, 1e-4);
  // Facing the path, it stands aside.
  EXPECT_FLOAT_EQ(costsOf("path_angle", r)[0], 0.0f);
}

TEST_F(Critics, PreferForwardChargesReversing) {
  Rollouts r = testing::restingRollouts(2, kSteps);
  r.vx.row(0).setConstant(-0.1f);
  r.vx.row(1).setConstant(0.3f);
  const Eigen::ArrayXf c = costsOf("prefer_forward", r);
  EXPECT_NEAR(c[0], 5.0f * 0.1f * kDt * kSteps, 1e-5);
  EXPECT_FLOAT_EQ(c[1], 0.0f);
}

TEST_F(Critics, TwirlingIsTheMeanTurnRate) {
  Rollouts r = testing::restingRollouts(1, kSteps);
  r.wz.row(0).setConstant(-0.5f);
  EXPECT_NEAR(costsOf("twirling", r)[0], 10.0f * 0.5f, 1e-5);
}

TEST(CriticManager, LoadsCriticsByNameInOrder) {
  const Params params;
  EXPECT_EQ(CriticManager(kDefaultCritics, params).size(), 8u);
  EXPECT_EQ(CriticManager("twirling,goal", params).size(), 2u);
  EXPECT_THROW(CriticManager("constraint,teleport", params), std::invalid_argument);
}

}  // namespace
}  // namespace mrpb::mppi
