// Costmap obstacle extraction and TEB's obstacle-to-pose association.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "mrpb/teb/obstacles.hpp"

namespace mrpb::teb {
namespace {

TEST(CostmapObstacles, TakesLethalCellCentresAndSkipsFarCellsBehind) {
  std::vector<std::uint8_t> cells(100, MRPB_COST_FREE);
  cells[5 * 10 + 5] = MRPB_COST_LETHAL;   // ahead of the robot
  cells[5 * 10 + 0] = MRPB_COST_LETHAL;   // 0.2 m behind it
  cells[3 * 10 + 7] = MRPB_COST_UNKNOWN;  // not an obstacle
  cells[9 * 10 + 9] = MRPB_COST_LETHAL;   // outside TEB's loop bound (last row and column)
  const mrpb_costmap_view map{sizeof(mrpb_costmap_view), 10, 10, 0.1, 0.0, 0.0, cells.data()};
  const Pose2 robot{0.25, 0.55, 0.0};
  std::vector<Vec2> all = costmapObstacles(map, robot, 1.5);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_NEAR(all[0].x, 0.05, 1e-12);
  EXPECT_NEAR(all[1].x, 0.55, 1e-12);
  EXPECT_NEAR(all[1].y, 0.55, 1e-12);
  std::vector<Vec2> ahead = costmapObstacles(map, robot, 0.1);
  ASSERT_EQ(ahead.size(), 1u);
  EXPECT_NEAR(ahead[0].x, 0.55, 1e-12);
}

TEST(Association, ForcesCloseObstaclesAndKeepsTheNearestOnEachSide) {
  Band band;
  band.poses = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  band.dts = {0.3, 0.3};
  const std::vector<Vec2> obs{
      {1.0, 0.3},   // 0: left, 0.3 m < 0.6 m: forced
      {1.0, 0.9},   // 1: left, nearest unforced on the left
      {1.0, 1.5},   // 2: left, farther
      {1.0, -1.2},  // 3: right, the only one
      {1.0, -2.5},  // 4: beyond the 2 m cutoff
      {1.2, -0.5},  // 5: right, forced (0.54 m)
  };
  const std::vector<ObstacleLink> links = associateObstacles(band, obs, {0.4, 1.5, 5.0});
  std::vector<int> ids;
  for (const ObstacleLink& l : links) {
    EXPECT_EQ(l.pose, 1);  // only interior poses
    ids.push_back(l.obstacle);
  }
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<int>{0, 1, 3, 5}));
}

TEST(Association, SideFollowsThePoseHeading) {
  Band band;
  band.poses = {{0, 0, 0}, {1, 0, M_PI}, {2, 0, 0}};  // the middle pose faces -x
  band.dts = {0.3, 0.3};
  const std::vector<Vec2> obs{{1.0, 1.0}, {1.0, 1.2}, {1.0, -1.1}, {1.0, -1.3}};
  const std::vector<ObstacleLink> links = associateObstacles(band, obs, {0.4, 1.5, 5.0});
  std::vector<int> ids;
  for (const ObstacleLink& l : links) ids.push_back(l.obstacle);
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<int>{0, 2}));
}

// The association as the spec states it: every pose against every obstacle in index order.
std::vector<ObstacleLink> bruteForceAssociation(const Band& band, const std::vector<Vec2>& obs,
                                                const AssociationDef& def) {
  const double force = def.min_obstacle_dist * def.force_inclusion_factor;
  const double cutoff = def.min_obstacle_dist * def.cutoff_factor;
  std::vector<ObstacleLink> links;
  for (int i = 1; i < band.size() - 1; ++i) {
    const Pose2& p = band.poses[i];
    double best[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
    int nearest[2] = {-1, -1};
    for (int k = 0; k < static_cast<int>(obs.size()); ++k) {
      const double dx = obs[k].x - p.x, dy = obs[k].y - p.y, d_sq = dx * dx + dy * dy;
      if (d_sq < force * force) {
        links.push_back({i, k});
      } else if (d_sq <= cutoff * cutoff) {
        const int side = std::cos(p.theta) * dy - std::sin(p.theta) * dx > 0.0 ? 0 : 1;
        if (d_sq < best[side]) {
          best[side] = d_sq;
          nearest[side] = k;
        }
      }
    }
    for (int side : {0, 1})
      if (nearest[side] >= 0) links.push_back({i, nearest[side]});
  }
  return links;
}

TEST(Association, EqualsTheBruteForceScanOnRandomScenes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0), yaw(-M_PI, M_PI);
  for (int scene = 0; scene < 40; ++scene) {
    // Cell centres of a 0.05 m lattice (equal distances everywhere) and a few off-lattice points.
    std::vector<Vec2> obs;
    for (int k = 0; k < 300; ++k) {
      const double x = 0.05 * std::round(u(rng) / 0.05) + 0.025;
      const double y = 0.05 * std::round(u(rng) / 0.05) + 0.025;
      obs.push_back(k % 10 == 0 ? Vec2{u(rng), u(rng)} : Vec2{x, y});
    }
    Band band;
    for (int i = 0; i < 30; ++i) {
      // Poses on the lattice too (ties), some far outside the obstacles' extent.
      const double s = i % 7 == 0 ? 3.0 : 1.0;
      band.poses.push_back({s * 0.05 * std::round(u(rng) / 0.05), 0.05 * std::round(u(rng) / 0.05),
                            i % 3 == 0 ? 0.0 : yaw(rng)});
    }
    band.dts.assign(29, 0.3);
    const AssociationDef def =
        scene % 2 ? AssociationDef{0.4, 1.5, 5.0} : AssociationDef{0.2, 1.0, 3.0};
    const std::vector<ObstacleLink> fast = associateObstacles(band, obs, def);
    const std::vector<ObstacleLink> ref = bruteForceAssociation(band, obs, def);
    ASSERT_EQ(fast.size(), ref.size()) << "scene " << scene;
    for (std::size_t k = 0; k < ref.size(); ++k) {
      EXPECT_EQ(fast[k].pose, ref[k].pose) << "scene " << scene << ", link " << k;
      EXPECT_EQ(fast[k].obstacle, ref[k].obstacle) << "scene " << scene << ", link " << k;
    }
  }
  EXPECT_TRUE(
      associateObstacles(Band{{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {0.3, 0.3}}, {}, {0.4, 1.5, 5.0})
          .empty());
}

}  // namespace
}  // namespace mrpb::teb
