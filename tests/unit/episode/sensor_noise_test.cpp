#include "sensor_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace mrpb {
namespace {

LaserScan scan() {
  LaserScan s;
  s.range_min = 0.1;
  s.range_max = 30.0;
  s.ranges = {0.1f, 5.0f, 29.999f, std::numeric_limits<float>::infinity()};
  return s;
}

TEST(SensorNoise, WithoutNoiseEverythingPassesUnchanged) {
  SensorNoise n({}, 7);
  const Pose2 p{1.0, 2.0, 0.5};
  const Pose2 q = n.pose(p);
  EXPECT_EQ(q.x, p.x);
  EXPECT_EQ(q.theta, p.theta);
  LaserScan s = scan();
  n.scan(s);
  EXPECT_EQ(s.ranges, scan().ranges);
}

TEST(SensorNoise, IsSeededAndKeepsRangesWithinTheLaser) {
  const NoiseDef def{.laser_range = 0.05, .pose_xy = 0.02, .pose_yaw = 0.01};
  SensorNoise a(def, 3), b(def, 3), c(def, 4);
  LaserScan sa = scan(), sb = scan(), sc = scan();
  a.scan(sa);
  b.scan(sb);
  c.scan(sc);
  EXPECT_EQ(sa.ranges, sb.ranges);
  EXPECT_NE(sa.ranges, sc.ranges);
  for (const float r : sa.ranges) {
    if (std::isfinite(r)) {
      EXPECT_TRUE(r >= 0.1f && r < 30.0f) << r;
    }
  }
  EXPECT_TRUE(std::isinf(sa.ranges.back())) << "no return stays no return";
  EXPECT_EQ(a.pose({1, 2, 3}).x, b.pose({1, 2, 3}).x);
}

TEST(SensorNoise, HasTheSigmaItIsGiven) {
  SensorNoise n({.pose_xy = 0.02}, 11);
  double sum = 0.0, sum2 = 0.0;
  const int k = 20000;
  for (int i = 0; i < k; ++i) {
    const double dx = n.pose({0, 0, 0}).x;
    sum += dx;
    sum2 += dx * dx;
  }
  EXPECT_NEAR(sum / k, 0.0, 0.001);
  EXPECT_NEAR(std::sqrt(sum2 / k), 0.02, 0.001);
}

}  // namespace
}  // namespace mrpb
