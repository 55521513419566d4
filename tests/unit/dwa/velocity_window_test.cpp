#include <gtest/gtest.h>

#include <algorithm>

#include "mrpb/dwa/velocity_window.hpp"

namespace mrpb::dwa {
namespace {

const WindowLimits kMrpb{0.0, 0.55, 1.0, 2.5, 3.2};

TEST(DwaWindow, MovingRobotWindowIsClippedByLimitsAndAcceleration) {
  const VelocityWindow w = dynamicWindow({0.3, 0.0, 0.5}, kMrpb, 0.2);
  EXPECT_DOUBLE_EQ(w.x.min, 0.0);          // max(0, 0.3 - 2.5*0.2)
  EXPECT_DOUBLE_EQ(w.x.max, 0.55);         // min(0.55, 0.3 + 0.5)
  EXPECT_NEAR(w.theta.min, -0.14, 1e-12);  // max(-1, 0.5 - 3.2*0.2)
  EXPECT_DOUBLE_EQ(w.theta.max, 1.0);      // min(1, 0.5 + 0.64)
  EXPECT_EQ(w.y.min, 0.0);
  EXPECT_EQ(w.y.max, 0.0);
}

TEST(DwaWindow, StandingRobotWindowIsTheAccelerationReach) {
  const VelocityWindow w = dynamicWindow({0.0, 0.0, 0.0}, kMrpb, 0.2);
  EXPECT_DOUBLE_EQ(w.x.min, 0.0);
  EXPECT_DOUBLE_EQ(w.x.max, 0.5);
  EXPECT_DOUBLE_EQ(w.theta.min, -0.64);
  EXPECT_DOUBLE_EQ(w.theta.max, 0.64);
}

TEST(DwaSampling, EvenlySpacedWithBothEnds) {
  std::vector<double> s;
  sampleRange({0.0, 0.55}, 3, s);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_DOUBLE_EQ(s[1], 0.275);
  EXPECT_EQ(s[2], 0.55);
}

TEST(DwaSampling, ZeroIsInsertedWhenTheRangeCrossesIt) {
  std::vector<double> s;
  sampleRange({-0.64, 0.64}, 20, s);
  ASSERT_EQ(s.size(), 21u);
  EXPECT_EQ(s.front(), -0.64);
  EXPECT_EQ(s.back(), 0.64);
  EXPECT_EQ(std::count(s.begin(), s.end(), 0.0), 1);
  EXPECT_EQ(s[10], 0.0);
  EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
  EXPECT_NEAR(s[1] - s[0], 1.28 / 19, 1e-12);
}

TEST(DwaSampling, CollapsedRangeGivesOneSampleAndOneBecomesTwo) {
  std::vector<double> s;
  sampleRange({0.3, 0.3}, 20, s);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0], 0.3);
  s.clear();
  sampleRange({0.1, 0.4}, 1, s);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0], 0.1);
  EXPECT_EQ(s[1], 0.4);
}

TEST(DwaSampling, WindowOrderIsVxOuterThetaInner) {
  std::vector<mrpb_twist2> s;
  sampleWindow(dynamicWindow({0.0, 0.0, 0.0}, kMrpb, 0.2), 3, 20, s);
  ASSERT_EQ(s.size(), 3u * 21u);
  EXPECT_EQ(s[0].vx, 0.0);
  EXPECT_DOUBLE_EQ(s[0].omega, -0.64);
  EXPECT_DOUBLE_EQ(s[20].omega, 0.64);
  EXPECT_DOUBLE_EQ(s[21].vx, 0.25);
  EXPECT_DOUBLE_EQ(s[21].omega, -0.64);
  EXPECT_EQ(s[62].vx, 0.5);
  for (const mrpb_twist2& v : s) EXPECT_EQ(v.vy, 0.0);
}

}  // namespace
}  // namespace mrpb::dwa
