#include "mrpb/pedestrian.hpp"

#include <gtest/gtest.h>

#include "mrpb/error.hpp"

namespace mrpb {
namespace {

// An L-shaped walk: 2 s east at 1 m/s, then 2 s north at 1 m/s; period 4 s when looping.
Pedestrian lWalk(bool loop) {
  Pedestrian p;
  p.name = "walker";
  p.loop = loop;
  p.waypoints = {{0.0, {0.0, 0.0}}, {2.0, {2.0, 0.0}}, {4.0, {2.0, 2.0}}};
  return p;
}

void expectNear(Vec2 actual, double x, double y) {
  EXPECT_NEAR(actual.x, x, 1e-12);
  EXPECT_NEAR(actual.y, y, 1e-12);
}

TEST(Pedestrian, InterpolatesLinearlyBetweenWaypoints) {
  const Pedestrian p = lWalk(true);
  expectNear(p.positionAt(0.0), 0.0, 0.0);
  expectNear(p.positionAt(0.5), 0.5, 0.0);
  expectNear(p.positionAt(3.25), 2.0, 1.25);
  expectNear(p.velocityAt(0.5), 1.0, 0.0);
  expectNear(p.velocityAt(3.25), 0.0, 1.0);
}

TEST(Pedestrian, AtAWaypointTheNextSegmentApplies) {
  const Pedestrian p = lWalk(true);
  expectNear(p.positionAt(2.0), 2.0, 0.0);
  expectNear(p.velocityAt(2.0), 0.0, 1.0);
}

TEST(Pedestrian, LoopJumpsBackToTheFirstWaypoint) {
  const Pedestrian p = lWalk(true);
  expectNear(p.positionAt(3.999), 2.0, 1.999);
  expectNear(p.positionAt(4.0), 0.0, 0.0);
  expectNear(p.positionAt(5.0), 1.0, 0.0);
  expectNear(p.positionAt(4.0 * 25 + 3.5), 2.0, 1.5);
  expectNear(p.velocityAt(4.0 * 25 + 1.0), 1.0, 0.0);
}

TEST(Pedestrian, WithoutLoopHoldsTheLastPosition) {
  const Pedestrian p = lWalk(false);
  expectNear(p.positionAt(3.0), 2.0, 1.0);
  expectNear(p.positionAt(4.0), 2.0, 2.0);
  expectNear(p.positionAt(100.0), 2.0, 2.0);
  expectNear(p.velocityAt(100.0), 0.0, 0.0);
}

TEST(Pedestrian, LaterFirstWaypointWaitsThereAndLoopsOverTheScriptSpan) {
  Pedestrian p;
  p.waypoints = {{1.0, {0.0, 0.0}}, {3.0, {4.0, 0.0}}};
  expectNear(p.positionAt(0.5), 0.0, 0.0);
  expectNear(p.velocityAt(0.5), 0.0, 0.0);
  expectNear(p.positionAt(2.0), 2.0, 0.0);
  expectNear(p.positionAt(3.5), 1.0, 0.0);  // period 2 s from t = 1 s
}

TEST(Pedestrian, SingleWaypointStandsStill) {
  Pedestrian p;
  p.waypoints = {{0.0, {3.0, -1.0}}};
  expectNear(p.positionAt(7.0), 3.0, -1.0);
  expectNear(p.velocityAt(7.0), 0.0, 0.0);
}

TEST(Pedestrian, NoWaypointsIsAnError) {
  Pedestrian p;
  p.name = "ghost";
  EXPECT_THROW(p.positionAt(0.0), Error);
}

}  // namespace
}  // namespace mrpb
