#include <gtest/gtest.h>

#include <cmath>

#include "mrpb/dwa/critics/obstacle_critic.hpp"
#include "mrpb/dwa/footprint.hpp"
#include "test_scene.hpp"

namespace mrpb::dwa {
namespace {

using testing::TestMap;

// Robot at (1, 1) on a 40 x 40 map of 0.05 m cells: centre cell (20, 20), vertex 0 at x = 1.18,
// in cell (23, 20).
class DwaObstacleTest : public ::testing::Test {
 protected:
  TestMap map{40, 40, 0.05};
  plugin::CostmapView view{map.view()};
  const std::vector<Point2> fp = plugin::paddedCircleFootprint<Point2>(0.17, 0.01);

  double cost(double x, double y, double scale = 1.0) {
    return footprintCost(view, {x, y, 0.0}, scale, fp);
  }
};

TEST_F(DwaObstacleTest, LethalOrUnknownOnAnEdgeFailsButNotInside) {
  EXPECT_EQ(cost(1.0, 1.0), 0.0);
  map.set(23, 20, 100);
  EXPECT_EQ(cost(1.0, 1.0), 100.0);
  map.set(23, 20, MRPB_COST_LETHAL);
  EXPECT_EQ(cost(1.0, 1.0), -1.0);
  map.set(23, 20, MRPB_COST_UNKNOWN);
  EXPECT_EQ(cost(1.0, 1.0), -1.0);
  map.set(23, 20, 0);
  map.set(20, 20, MRPB_COST_LETHAL);  // the centre: not on an edge
  EXPECT_EQ(cost(1.0, 1.0), 0.0);
  EXPECT_EQ(cost(0.1, 1.0), -1.0);  // vertex 8 off the map
}

TEST_F(DwaObstacleTest, CriticRejectsTrajectoryTouchingLethalAndCountsTheCentre) {
  ObstacleCritic critic;
  critic.setFootprint(fp);
  critic.setCostmap(&view);
  Trajectory t;
  t.velocity = {0.2, 0.0, 0.0};
  testing::setPoses(t, {{1.0, 1.0, 0.0}, {1.0, 0.5, 0.0}});
  auto score = [&] {
    critic.prepare();
    return critic.score(t);
  };
  EXPECT_EQ(score(), 0.0);
  map.set(20, 10, 77);  // centre cell of the second pose
  EXPECT_EQ(score(), 77.0);
  map.set(20, 20, 254);  // the first pose's centre: interior, so a cost, not a rejection
  EXPECT_EQ(score(), 254.0);
  map.set(23, 10, MRPB_COST_LETHAL);  // an edge of the second pose
  EXPECT_EQ(score(), ObstacleCritic::kFootprintInCollision);
}

TEST_F(DwaObstacleTest, FootprintGrowsWithSpeed) {
  const ObstacleCritic::Settings s;  // 0.55 m/s, from 0.25 m/s, by up to 0.2
  EXPECT_EQ(ObstacleCritic::scalingFactor({0.2, 0, 0}, s), 1.0);
  EXPECT_EQ(ObstacleCritic::scalingFactor({0.25, 0, 0}, s), 1.0);
  EXPECT_NEAR(ObstacleCritic::scalingFactor({0.4, 0, 0}, s), 1.1, 1e-12);
  EXPECT_NEAR(ObstacleCritic::scalingFactor({0.55, 0, 0}, s), 1.2, 1e-12);
  // Cell (24, 20) covers x in [1.20, 1.25): missed by the 0.18 m polygon, hit at scale 1.2.
  map.set(24, 20, MRPB_COST_LETHAL);
  ObstacleCritic critic;
  critic.setFootprint(fp);
  critic.setCostmap(&view);
  Trajectory t;
  testing::setPoses(t, {{1.0, 1.0, 0.0}});
  critic.prepare();
  t.velocity = {0.2, 0.0, 0.0};
  EXPECT_EQ(critic.score(t), 0.0);
  t.velocity = {0.55, 0.0, 0.0};
  EXPECT_EQ(critic.score(t), ObstacleCritic::kFootprintInCollision);
}

}  // namespace
}  // namespace mrpb::dwa

namespace mrpb::dwa {
namespace {

// The critic's free-box shortcut must agree with rasterising every pose.
TEST(DwaObstacleCrossCheck, ShortcutMatchesFullRasterisation) {
  TestMap map(60, 60, 0.05);
  std::uint32_t state = 12345;
  auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  for (int i = 0; i < 40; ++i) map.set(next() % 60, next() % 60, (next() % 3) ? 254 : 90);
  plugin::CostmapView view(map.view());
  ObstacleCritic critic;
  const std::vector<Point2> fp = plugin::paddedCircleFootprint<Point2>(0.17, 0.01);
  critic.setFootprint(fp);
  critic.setCostmap(&view);
  critic.prepare();
  int rejected = 0, free = 0;
  for (int i = 0; i < 3000; ++i) {
    const mrpb_pose2 p{(next() % 3000) / 1000.0, (next() % 3000) / 1000.0,
                       (next() % 6283) / 1000.0};
    Trajectory t;
    t.velocity = {(next() % 56) / 100.0, 0.0, 0.0};
    testing::setPoses(t, {p});
    const double scale = ObstacleCritic::scalingFactor(t.velocity, {});
    double expected = footprintCost(view, p, scale, fp);
    int mx, my;
    if (expected < 0.0) {
      expected = ObstacleCritic::kFootprintInCollision;
    } else if (view.worldToMap(p.x, p.y, mx, my)) {
      expected = std::max(expected, static_cast<double>(view.cost(mx, my)));
    }
    ASSERT_EQ(critic.score(t), expected) << p.x << " " << p.y << " " << p.theta;
    rejected += expected < 0.0;
    free += expected == 0.0;
  }
  EXPECT_GT(rejected, 100);  // both branches are exercised
  EXPECT_GT(free, 100);
}

}  // namespace
}  // namespace mrpb::dwa
