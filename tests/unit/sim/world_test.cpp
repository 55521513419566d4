#include "mrpb/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "mrpb/error.hpp"
#include "test_grids.hpp"

namespace mrpb {
namespace {

// Box2D computes in float: positions agree with the double-precision hand values to ~1e-6 m.
constexpr double kFloatTol = 2e-5;

// 10 x 10 m of free floor centred on the origin, 5 cm cells.
WorldDef openFloor() {
  WorldDef d;
  d.truth = testing::makeMap(200, 200, 0.05, kOccupancyFree, -5.0, -5.0);
  return d;
}

TEST(World, StraightLineFollowsTheAccelerationLimit) {
  World w(openFloor());
  w.setCommand({0.5, 0.0});
  // dv = 2.5 * 0.01 = 0.025 per step, so step k moves 0.01 * 0.025 k until v = 0.5 at step 20.
  w.advance(0.1);
  EXPECT_NEAR(w.time(), 0.1, 1e-12);
  EXPECT_NEAR(w.robotPose().x, 0.01 * 0.025 * 55, kFloatTol);
  EXPECT_NEAR(w.robotVelocity().v, 0.25, 1e-12);
  w.advance(0.9);
  EXPECT_NEAR(w.robotPose().x, 0.01 * 0.025 * 210 + 80 * 0.005, kFloatTol);
  EXPECT_NEAR(w.robotPose().y, 0.0, kFloatTol);
  EXPECT_NEAR(w.robotPose().theta, 0.0, 1e-12);
  EXPECT_NEAR(w.robotVelocity().v, 0.5, 1e-12);
  EXPECT_TRUE(w.collisions().empty());
}

TEST(World, HeadingSetsTheDirectionOfTravel) {
  WorldDef d = openFloor();
  d.start = {1.0, -1.0, 0.5 * std::numbers::pi};
  World w(std::move(d));
  w.setCommand({0.5, 0.0});
  w.advance(1.0);
  EXPECT_NEAR(w.robotPose().x, 1.0, kFloatTol);
  EXPECT_NEAR(w.robotPose().y, -1.0 + 0.4525, kFloatTol);
}

TEST(World, RotatesInPlaceUnderTheAngularLimit) {
  World w(openFloor());
  w.setCommand({0.0, 1.0});
  // domega = 3.2 * 0.01 = 0.032 per step: 0.032 k for k <= 31, then 1 rad/s.
  w.advance(1.0);
  EXPECT_NEAR(w.robotPose().theta, 0.01 * (0.032 * 496 + 69 * 1.0), 1e-5);
  EXPECT_NEAR(w.robotPose().x, 0.0, 1e-9);
  EXPECT_NEAR(w.robotPose().y, 0.0, 1e-9);
  EXPECT_NEAR(w.robotVelocity().omega, 1.0, 1e-12);
}

TEST(World, ClampsOverLimitCommands) {
  World w(openFloor());
  w.setCommand({2.0, -5.0});
  w.advance(1.0);
  EXPECT_DOUBLE_EQ(w.robotVelocity().v, 0.55);
  EXPECT_DOUBLE_EQ(w.robotVelocity().omega, -1.0);
  w.setCommand({-3.0, 5.0});
  w.advance(1.0);
  EXPECT_DOUBLE_EQ(w.robotVelocity().v, -0.2);
  EXPECT_DOUBLE_EQ(w.robotVelocity().omega, 1.0);
}

TEST(World, DrivingIntoAWallIsAStaticCollision) {
  WorldDef d = openFloor();
  for (int y = 0; y < 200; ++y) d.truth.at(120, y) = kOccupancyOccupied;  // wall face x = 1.0
  World w(std::move(d));
  EXPECT_EQ(w.staticRectangleCount(), 1u);
  w.setCommand({0.5, 0.0});
  w.advance(4.0);
  ASSERT_FALSE(w.collisions().empty());
  const CollisionEvent& e = w.collisions().front();
  EXPECT_EQ(e.kind, CollisionEvent::Kind::kStatic);
  EXPECT_EQ(e.pedestrian, -1);
  EXPECT_NEAR(e.point.x, 1.0, 0.01);
  EXPECT_NEAR(e.point.y, 0.0, 0.01);
  // Touching begins when the disc reaches x = 0.83; after the 0.2 s ramp x = 0.5 t - 0.0475.
  EXPECT_NEAR(e.time, (0.83 + 0.0475) / 0.5, 0.021);
  // The wall stops the robot.
  EXPECT_NEAR(w.robotPose().x, 0.83, 0.01);
}

// What an episode on a shared scene hands the World: the obstacles merged, the map's geometry
// without its cells.
TEST(World, GivenMergedObstaclesItNeedsOnlyTheMapsGeometry) {
  WorldDef walled = openFloor();
  for (int y = 0; y < 200; ++y) walled.truth.at(120, y) = kOccupancyOccupied;
  WorldDef given;
  given.truth.info = walled.truth.info;
  given.obstacles = std::make_shared<const std::vector<CellRect>>(mergeObstacleCells(walled.truth));
  World a(std::move(walled));
  World b(std::move(given));
  EXPECT_EQ(b.staticRectangleCount(), a.staticRectangleCount());
  for (World* w : {&a, &b}) {
    w->setCommand({0.5, 0.0});
    w->advance(4.0);
  }
  ASSERT_EQ(b.collisions().size(), a.collisions().size());
  ASSERT_FALSE(a.collisions().empty());
  EXPECT_EQ(b.collisions().front().time, a.collisions().front().time);
  EXPECT_EQ(b.robotPose().x, a.robotPose().x);
  WorldDef cellless;
  cellless.truth.info = openFloor().truth.info;
  EXPECT_THROW(World{std::move(cellless)}, Error);  // no cells and no obstacles
}

TEST(World, PedestrianWalkingIntoAStandingRobotIsAPedestrianCollision) {
  WorldDef d = openFloor();
  Pedestrian far;
  far.name = "far";
  far.waypoints = {{0.0, {-4.0, 4.0}}, {10.0, {4.0, 4.0}}};
  Pedestrian walker;
  walker.name = "walker";
  walker.radius = 0.25;
  walker.loop = false;
  walker.waypoints = {{0.0, {2.0, 0.0}}, {8.0, {-2.0, 0.0}}};  // 0.5 m/s toward -x
  d.pedestrians = {far, walker};
  World w(std::move(d));
  w.advance(5.0);
  ASSERT_FALSE(w.collisions().empty());
  const CollisionEvent& e = w.collisions().front();
  EXPECT_EQ(e.kind, CollisionEvent::Kind::kPedestrian);
  EXPECT_EQ(e.pedestrian, 1);
  // Discs touch when the centres are 0.42 m apart: walker at x = 0.42 after 1.58 m.
  EXPECT_NEAR(e.time, (2.0 - 0.42) / 0.5, 0.021);
  EXPECT_NEAR(e.point.x, 0.17, 0.02);
  EXPECT_NEAR(e.point.y, 0.0, 1e-3);
}

TEST(World, PedestrianStatesFollowTheScripts) {
  WorldDef d = openFloor();
  Pedestrian p;
  p.radius = 0.3;
  p.waypoints = {{0.0, {1.0, 1.0}}, {2.0, {1.0, 2.0}}, {4.0, {1.0, 1.0}}};
  d.pedestrians = {p};
  World w(std::move(d));
  w.advance(2.5);
  ASSERT_EQ(w.pedestrianStates().size(), 1u);
  const PedestrianState& s = w.pedestrianStates()[0];
  EXPECT_NEAR(s.position.x, 1.0, 1e-12);
  EXPECT_NEAR(s.position.y, 1.75, 1e-12);
  EXPECT_NEAR(s.velocity.y, -0.5, 1e-12);
  EXPECT_DOUBLE_EQ(s.radius, 0.3);
}

TEST(World, ScriptRestartTeleportsInsteadOfSweepingThroughTheRobot) {
  WorldDef d = openFloor();
  Pedestrian p;
  p.radius = 0.2;
  // Around the robot at 1 m, then the loop restarts: the jump (1, 0) -> (-1, 0) crosses it.
  p.waypoints = {{0.0, {-1.0, 0.0}}, {1.0, {-1.0, 1.0}}, {3.0, {1.0, 1.0}}, {4.0, {1.0, 0.0}}};
  d.pedestrians = {p};
  World w(std::move(d));
  w.advance(6.0);
  EXPECT_TRUE(w.collisions().empty());
  EXPECT_NEAR(w.pedestrianStates()[0].position.y, 1.0, 1e-12);
}

TEST(World, SameCommandsGiveBitIdenticalTrajectories) {
  const auto run = [] {
    WorldDef d = openFloor();
    for (int y = 0; y < 200; ++y) d.truth.at(150, y) = kOccupancyOccupied;
    Pedestrian p;
    p.waypoints = {{0.0, {1.5, -2.0}}, {6.0, {1.5, 2.0}}};
    d.pedestrians = {p};
    World w(std::move(d));
    std::vector<Pose2> poses;
    for (int i = 0; i < 60; ++i) {
      w.setCommand({0.6 * std::sin(0.3 * i), std::cos(0.7 * i)});
      w.advance(0.2);
      poses.push_back(w.robotPose());
    }
    return std::make_pair(poses, w.collisions().size());
  };
  const auto a = run();
  const auto b = run();
  ASSERT_EQ(a.first.size(), b.first.size());
  for (std::size_t i = 0; i < a.first.size(); ++i) {
    EXPECT_TRUE(a.first[i].x == b.first[i].x && a.first[i].y == b.first[i].y &&
                a.first[i].theta == b.first[i].theta)
        << "pose " << i;
  }
  EXPECT_EQ(a.second, b.second);
}

TEST(World, RejectsBadDefinitionsAndPartialSteps) {
  WorldDef bad_step = openFloor();
  bad_step.time_step = 0.0;
  EXPECT_THROW(World{bad_step}, Error);
  WorldDef bad_script = openFloor();
  Pedestrian p;
  p.waypoints = {{0.0, {0.0, 0.0}}, {0.0, {1.0, 0.0}}};
  bad_script.pedestrians = {p};
  EXPECT_THROW(World{bad_script}, Error);
  World w(openFloor());
  EXPECT_THROW(w.setCommand({std::nan(""), 0.0}), Error);
  EXPECT_THROW(w.advance(0.015), Error);
  EXPECT_THROW(w.advance(-0.01), Error);
  w.advance(0.0);
  EXPECT_EQ(w.time(), 0.0);
}

}  // namespace
}  // namespace mrpb
