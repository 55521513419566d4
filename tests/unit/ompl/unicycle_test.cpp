#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mrpb/ompl_local/unicycle.hpp"

namespace mrpb::ompl_local {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Unicycle, QuarterCircleArc) {
  // v = 0.5, omega = 0.5: radius 1 m; after pi s a quarter... pi/2 rad takes pi s.
  const mrpb_pose2 p = advanceArc({1.0, 2.0, 0.0}, 0.5, 0.5, kPi);
  EXPECT_NEAR(p.x, 1.0 + 1.0, 1e-12);
  EXPECT_NEAR(p.y, 2.0 + 1.0, 1e-12);
  EXPECT_NEAR(p.theta, kPi / 2, 1e-12);
}

TEST(Unicycle, ReverseArcAndStraightLine) {
  // Backwards at 0.2 m/s turning at -0.4 rad/s from heading pi/2: radius 0.5 m.
  const mrpb_pose2 p = advanceArc({0.0, 0.0, kPi / 2}, -0.2, -0.4, kPi / 0.4);  // half turn
  EXPECT_NEAR(p.x, -1.0, 1e-12);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
  const mrpb_pose2 q = advanceArc({0.0, 0.0, kPi / 4}, 0.3, 0.0, 2.0);
  EXPECT_NEAR(q.x, 0.6 * std::cos(kPi / 4), 1e-12);
  EXPECT_NEAR(q.y, 0.6 * std::sin(kPi / 4), 1e-12);
  EXPECT_NEAR(q.theta, kPi / 4, 1e-12);
}

TEST(Unicycle, PropagateAtSteadyVelocityFollowsTheArc) {
  const VelocityLimits limits;
  const UnicycleState s{0.0, 0.0, 0.0, 0.5, 1.0};
  const UnicycleState e = propagate(s, 0.5, 1.0, kPi / 2, 7, limits);  // radius 0.5, quarter turn
  EXPECT_NEAR(e.x, 0.5, 1e-12);
  EXPECT_NEAR(e.y, 0.5, 1e-12);
  EXPECT_NEAR(e.theta, kPi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(e.v, 0.5);
  EXPECT_DOUBLE_EQ(e.omega, 1.0);
}

TEST(Unicycle, PropagateRampsWithinAccelerationAndClampsCommands) {
  const VelocityLimits limits{-0.2, 0.55, 1.0, 2.5, 3.2};
  const UnicycleState s{};
  // 0.1 s in 4 steps at 2.5 m/s^2: v = 0.0625, 0.125, 0.1875, 0.25; x = sum v * 0.025.
  const UnicycleState e = propagate(s, 5.0, 0.0, 0.1, 4, limits);
  EXPECT_NEAR(e.v, 0.25, 1e-12);
  EXPECT_NEAR(e.x, 0.025 * (0.0625 + 0.125 + 0.1875 + 0.25), 1e-12);
  // The command beyond the limit is reached only up to the limit.
  const UnicycleState f = propagate(s, 5.0, -7.0, 2.0, 40, limits);
  EXPECT_DOUBLE_EQ(f.v, 0.55);
  EXPECT_DOUBLE_EQ(f.omega, -1.0);
}

}  // namespace
}  // namespace mrpb::ompl_local
