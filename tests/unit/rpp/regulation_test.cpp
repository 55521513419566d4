#include "mrpb/rpp/regulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mrpb::rpp {
namespace {

TEST(Lookahead, ScalesWithSpeedWithinItsBounds) {
  Params p;
  EXPECT_DOUBLE_EQ(lookaheadDistance(p, 0.4), 0.6);   // 0.4 m/s x 1.5 s
  EXPECT_DOUBLE_EQ(lookaheadDistance(p, 0.05), 0.3);  // the minimum
  EXPECT_DOUBLE_EQ(lookaheadDistance(p, -0.55), 0.825);
  EXPECT_DOUBLE_EQ(lookaheadDistance(p, 2.0), 0.9);  // the maximum
  p.use_velocity_scaled_lookahead_dist = false;
  EXPECT_DOUBLE_EQ(lookaheadDistance(p, 2.0), 0.6);
}

TEST(Carrot, IsWhereThePathLeavesTheCircle) {
  const std::vector<Point> path = {{0.0, 0.0}, {0.4, 0.0}, {0.8, 0.0}, {0.8, 0.4}};
  const Point c = carrot(path, 0.5);
  EXPECT_NEAR(c.x, 0.5, 1e-12);
  EXPECT_NEAR(c.y, 0.0, 1e-12);
  const Point turn = carrot(path, 0.85);  // on the leg going left: 0.8^2 + y^2 = 0.85^2
  EXPECT_NEAR(turn.x, 0.8, 1e-12);
  EXPECT_NEAR(turn.y, std::sqrt(0.85 * 0.85 - 0.64), 1e-12);
  EXPECT_DOUBLE_EQ(carrot(path, 5.0).y, 0.4);  // beyond the end: the end
}

TEST(Curvature, IsTheArcThroughTheCarrot) {
  EXPECT_DOUBLE_EQ(curvature({1.0, 1.0}), 1.0);  // a quarter circle of radius 1
  EXPECT_DOUBLE_EQ(curvature({1.0, 0.0}), 0.0);
  EXPECT_DOUBLE_EQ(curvature({0.0, -0.5}), -4.0);
}

TEST(Regulation, SlowsOnTightArcsNearObstaclesAndAtTheGoal) {
  const Params p;
  EXPECT_DOUBLE_EQ(curvatureConstraint(0.5, 1.0 / 0.45, 0.9), 0.25);  // r / r_min = 0.5
  EXPECT_DOUBLE_EQ(curvatureConstraint(0.5, 0.5, 0.9), 0.5);
  EXPECT_DOUBLE_EQ(proximityConstraint(0.5, 0.3, p), 0.25);  // clearance / 0.6
  EXPECT_DOUBLE_EQ(proximityConstraint(0.5, 0.7, p), 0.5);
  EXPECT_DOUBLE_EQ(approachConstraint(0.5, 0.3, 0.3, p), 0.25);    // 0.3 / 0.6 of the way
  EXPECT_DOUBLE_EQ(approachConstraint(0.5, 0.01, 0.01, p), 0.05);  // not below the minimum
  EXPECT_DOUBLE_EQ(approachConstraint(0.5, 1.0, 0.3, p), 0.5);
}

TEST(Regulation, TheLowerRegulationWinsAboveTheFloor) {
  const Params p;
  EXPECT_DOUBLE_EQ(regulatedSpeed(p, 0.55, 0.0, 10.0, 5.0, 5.0), 0.55);
  EXPECT_DOUBLE_EQ(regulatedSpeed(p, 0.55, 0.0, 0.3, 5.0, 5.0), 0.275);
  EXPECT_DOUBLE_EQ(regulatedSpeed(p, 0.55, 10.0, 0.3, 5.0, 5.0), 0.25);   // the floor
  EXPECT_DOUBLE_EQ(regulatedSpeed(p, 0.55, 10.0, 0.3, 0.3, 0.06), 0.05);  // approach goes lower
}

TEST(RotateToHeading, TurnsWithinTheAccelerationAndStopsOnTheHeading) {
  EXPECT_DOUBLE_EQ(rotateToHeading(2.0, 0.0, 1.0, 3.2, 0.2), 0.64);  // 3.2 x 0.2 from rest
  EXPECT_DOUBLE_EQ(rotateToHeading(-2.0, -0.8, 1.0, 3.2, 0.2), -1.0);
  EXPECT_DOUBLE_EQ(rotateToHeading(0.1, 1.0, 1.0, 3.2, 0.2), 0.5);  // 0.1 rad in one period
}

}  // namespace
}  // namespace mrpb::rpp
