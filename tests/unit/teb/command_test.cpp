// Command extraction from the band and TEB's saturation.
#include <gtest/gtest.h>

#include "mrpb/teb/command.hpp"

namespace mrpb::teb {
namespace {

TEST(Command, VelocityOfTheFirstInterval) {
  TebConfig cfg;
  Band b;
  b.poses = {{0, 0, 0}, {0.1, 0, 0.05}, {0.3, 0, 0.1}};
  b.dts = {0.25, 0.3};
  const auto cmd = extractCommand(b, cfg);
  ASSERT_TRUE(cmd);
  EXPECT_NEAR(cmd->v, 0.4, 1e-12);
  EXPECT_NEAR(cmd->omega, 0.2, 1e-12);
  b.poses[1] = {-0.1, 0, -0.05};
  EXPECT_NEAR(extractCommand(b, cfg)->v, -0.4, 1e-12);
  EXPECT_NEAR(extractCommand(b, cfg)->omega, -0.2, 1e-12);
}

TEST(Command, LookAheadIsShortenedOnceItsTimeReachesDtRefTimesK) {
  TebConfig cfg;
  cfg.control_look_ahead_poses = 3;
  Band b;
  b.poses = {{0, 0, 0}, {0.2, 0, 0}, {0.5, 0, 0}, {0.6, 0, 0}};
  b.dts = {0.5, 0.5, 0.5};
  // 0.5 < 0.9, then 1.0 >= 0.9: k = 2.
  EXPECT_NEAR(extractCommand(b, cfg)->v, 0.5 / 1.0, 1e-12);
  b.dts = {0.0, 0.0, 0.0};
  EXPECT_FALSE(extractCommand(b, cfg));
}

TEST(Command, SaturationClampsEachComponentOrBothProportionally) {
  const SaturationLimits lim{0.55, 0.2, 0.3, 0.55, false};
  Twist2 s = saturate({0.8, -0.6}, lim);
  EXPECT_NEAR(s.v, 0.55, 1e-12);
  EXPECT_NEAR(s.omega, -0.3, 1e-12);
  s = saturate({-0.5, 0.1}, lim);
  EXPECT_NEAR(s.v, -0.2, 1e-12);
  EXPECT_NEAR(s.omega, 0.1, 1e-12);
  SaturationLimits prop = lim;
  prop.proportional = true;
  s = saturate({0.8, -0.6}, prop);  // ratios 0.6875 and 0.5
  EXPECT_NEAR(s.v, 0.4, 1e-12);
  EXPECT_NEAR(s.omega, -0.3, 1e-12);
  SaturationLimits trans = lim;
  trans.max_vel_trans = 0.3;
  EXPECT_NEAR(saturate({0.5, 0.0}, trans).v, 0.3, 1e-12);
  SaturationLimits no_reverse = lim;
  no_reverse.max_vel_x_backwards = 0.0;
  EXPECT_EQ(saturate({-0.1, 0.0}, no_reverse).v, 0.0);
}

}  // namespace
}  // namespace mrpb::teb
