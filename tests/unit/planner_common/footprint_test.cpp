#include "mrpb/plugin/footprint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace mrpb::plugin {
namespace {

struct Point {
  double x, y;
};

TEST(CircleFootprint, SixteenGonPaddedAwayFromZeroBySign) {
  const std::vector<Point> fp = paddedCircleFootprint<Point>(0.17, 0.01);
  ASSERT_EQ(fp.size(), 16u);
  EXPECT_DOUBLE_EQ(fp[0].x, 0.18);
  EXPECT_DOUBLE_EQ(fp[0].y, 0.0);  // sin(0) = 0 exactly: no padding
  EXPECT_NEAR(fp[2].x, 0.17 * std::cos(std::numbers::pi / 4) + 0.01, 1e-15);
  // cos(pi/2) is a tiny positive number, so x is padded to about +0.01.
  EXPECT_NEAR(fp[4].x, 0.01, 1e-15);
  EXPECT_DOUBLE_EQ(fp[4].y, 0.18);
  EXPECT_DOUBLE_EQ(fp[8].x, -0.18);
  EXPECT_NEAR(fp[8].y, 0.01, 1e-15);
}

// The host's costmap and DWA computed k * 2 pi / 16, TEB yaw + 2 pi k / 16: one function gives
// both to the bit, so neither's trajectories moved when they started sharing it.
TEST(CircleFootprint, AngleIsBothFormerFormsBitForBit) {
  for (double yaw : {0.0, 0.3, -2.9, 3.1}) {
    for (int k = 0; k < kCircleFootprintVertices; ++k) {
      EXPECT_EQ(circleFootprintAngle(k, yaw),
                yaw + 2.0 * std::numbers::pi * k / kCircleFootprintVertices);
    }
  }
  for (int k = 0; k < kCircleFootprintVertices; ++k)
    EXPECT_EQ(circleFootprintAngle(k), k * 2.0 * std::numbers::pi / kCircleFootprintVertices);
}

TEST(CircleFootprint, InscribedRadiusReachesTheEdgeMidpoints) {
  const std::vector<Point> fp = paddedCircleFootprint<Point>(0.25, 0.0);
  const double r = circleFootprintInscribedRadius(0.25);
  for (std::size_t i = 0; i < fp.size(); ++i) {
    const Point& a = fp[i];
    const Point& b = fp[(i + 1) % fp.size()];
    EXPECT_NEAR(std::hypot(0.5 * (a.x + b.x), 0.5 * (a.y + b.y)), r, 1e-12) << i;
  }
  EXPECT_LT(r, 0.25);
}

}  // namespace
}  // namespace mrpb::plugin
