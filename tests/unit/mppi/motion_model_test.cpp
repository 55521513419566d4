#include "mrpb/mppi/motion_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "batch_scene.hpp"

namespace mrpb::mppi {
namespace {

using testing::kDt;
using testing::kLimits;

TEST(MotionModel, VelocitiesRampAtTheAccelerationLimits) {
  Rollouts r = testing::restingRollouts(1, 5);
  r.cvx.setConstant(0.3f);
  r.cwz.setConstant(-0.5f);
  predictVelocities(r, 0.0f, 0.0f, kLimits, kDt);
  // 2.5 m/s^2 x 0.05 s = 0.125 m/s per step; 3.2 rad/s^2 x 0.05 s = 0.16 rad/s.
  const float vx[] = {0.125f, 0.25f, 0.3f, 0.3f, 0.3f};
  const float wz[] = {-0.16f, -0.32f, -0.48f, -0.5f, -0.5f};
  for (int j = 0; j < 5; ++j) {
    EXPECT_FLOAT_EQ(r.vx(0, j), vx[j]) << j;
    EXPECT_FLOAT_EQ(r.wz(0, j), wz[j]) << j;
  }
}

TEST(MotionModel, TurnRatesStayWithinTheRobotsLimit) {
  Rollouts r = testing::restingRollouts(2, 3);
  r.cvx.row(0).setConstant(2.0f);
  r.cvx.row(1).setConstant(-2.0f);
  r.cwz.row(0).setConstant(5.0f);
  r.cwz.row(1).setConstant(-5.0f);
  predictVelocities(r, 0.5f, 0.9f, kLimits, kDt);
  EXPECT_FLOAT_EQ(r.vx(0, 2), 0.875f);  // beyond max_vx: the Constraint critic's business
  EXPECT_FLOAT_EQ(r.vx(1, 2), 0.125f);  // 0.5 - 3 x 0.125: still braking
  EXPECT_FLOAT_EQ(r.wz(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(r.wz(1, 2), 0.9f - 3 * 0.16f);
}

TEST(MotionModel, PosesMatchHandIntegration) {
  constexpr int kSteps = 20;
  Rollouts r = testing::restingRollouts(1, kSteps);
  for (int j = 0; j < kSteps; ++j) {
    r.vx(0, j) = 0.1f + 0.02f * j;
    r.wz(0, j) = 0.8f - 0.1f * j;
  }
  const mrpb_pose2 start{1.0, -2.0, 0.4};
  integratePoses(r, start, kDt);
  // Each step moves along the heading it starts with, then turns.
  double x = start.x, y = start.y, yaw = start.theta;
  for (int j = 0; j < kSteps; ++j) {
    x += r.vx(0, j) * std::cos(yaw) * kDt;
    y += r.vx(0, j) * std::sin(yaw) * kDt;
    yaw += r.wz(0, j) * kDt;
    EXPECT_NEAR(r.x(0, j), x, 1e-5) << j;
    EXPECT_NEAR(r.y(0, j), y, 1e-5) << j;
    EXPECT_NEAR(r.yaw(0, j), yaw, 1e-5) << j;
  }
}

}  // namespace
}  // namespace mrpb::mppi
