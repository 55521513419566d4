// Update bounds: each update recomputes only the box that can have changed, and the result
// still equals a from-scratch inflation of the merged static and obstacle layers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "costmap_test_util.hpp"
#include "mrpb/costmap.hpp"

namespace mrpb {
namespace {

using testing::costAt;
using testing::kNoReturn;
using testing::makeMap;
using testing::oneBeam;

constexpr double kRes = 0.05;

// 10 x 10 m, free, walled, with an unknown block.
OccupancyGrid roomMap() {
  OccupancyGrid map = makeMap(200, 200, kRes, kOccupancyFree);
  for (int i = 0; i < 200; ++i) {
    map.at(i, 0) = map.at(i, 199) = map.at(0, i) = map.at(199, i) = kOccupancyOccupied;
  }
  for (int y = 120; y < 150; ++y) {
    for (int x = 30; x < 70; ++x) map.at(x, y) = kOccupancyUnknown;
  }
  for (int y = 60; y < 140; ++y) map.at(100, y) = kOccupancyOccupied;
  return map;
}

// 360 beams from the sensor against a disc obstacle; those that miss it hold `miss` (inf: no
// return, NaN: an invalid reading that neither clears nor marks).
LaserScan scanOfDisc(const Pose2& sensor, double cx, double cy, double radius,
                     float miss = kNoReturn) {
  LaserScan scan;
  scan.origin = sensor;
  scan.angle_min = -std::numbers::pi;
  scan.angle_increment = 2.0 * std::numbers::pi / 360;
  for (int i = 0; i < 360; ++i) {
    const double a = sensor.theta + scan.angleOf(static_cast<std::size_t>(i));
    const double ux = std::cos(a);
    const double uy = std::sin(a);
    const double px = cx - sensor.x;
    const double py = cy - sensor.y;
    const double along = px * ux + py * uy;
    const double miss_sq = px * px + py * py - along * along;
    const double r_sq = radius * radius;
    scan.ranges.push_back(along > 0.0 && miss_sq <= r_sq
                              ? static_cast<float>(along - std::sqrt(r_sq - miss_sq))
                              : miss);
  }
  return scan;
}

TEST(CostmapBounds, GlobalPresetIsMrpbs) {
  const CostmapDef def = CostmapDef::global();
  EXPECT_FALSE(def.rolling_window);
  EXPECT_TRUE(def.static_layer && def.obstacle_layer && def.inflation_layer);
  EXPECT_DOUBLE_EQ(def.obstacle_range, 3.0);
  EXPECT_DOUBLE_EQ(def.raytrace_range, 4.0);
  EXPECT_DOUBLE_EQ(def.inflation_radius, 0.5);
  EXPECT_DOUBLE_EQ(def.cost_scaling_factor, 10.0);
  EXPECT_DOUBLE_EQ(def.robot_radius, 0.17);
  EXPECT_DOUBLE_EQ(def.footprint_padding, 0.01);
}

TEST(CostmapBounds, FirstUpdatesCoverTheMapThenOnlyWhatChanged) {
  const OccupancyGrid map = roomMap();
  LayeredCostmap c(CostmapDef::global(), &map);
  const Pose2 robot{2.0, 2.0, 0.0};
  c.update(robot, nullptr);
  EXPECT_EQ(c.lastUpdateBox().x1 - c.lastUpdateBox().x0, 200);
  // The inflation layer joins the previous update's bounds, which were the static map's.
  c.update(robot, nullptr);
  EXPECT_EQ(c.lastUpdateBox().x1 - c.lastUpdateBox().x0, 200);
  c.update(robot, nullptr);
  const CellBox box = c.lastUpdateBox();
  // Footprint (0.18 m) and inflation (0.5 m) around the robot: about 28 cells.
  EXPECT_LE(box.x1 - box.x0, 30);
  EXPECT_LE(box.y1 - box.y0, 30);
  EXPECT_TRUE(box.contains(40, 40));
}

TEST(CostmapBounds, UpdateFarFromAnObstacleLeavesIt) {
  const OccupancyGrid map = roomMap();
  LayeredCostmap c(CostmapDef::global(), &map);
  const Pose2 near{2.0, 2.0, 0.0};
  const LaserScan mark = oneBeam(near, 0.0, 1.0f);  // obstacle at (3, 2)
  c.update(near, &mark);
  c.update(near, nullptr);
  const CostGrid before = c.grid();
  ASSERT_EQ(costAt(c, 3.0, 2.0), kCostLethal);

  const Pose2 far{8.0, 8.0, 0.0};
  const LaserScan look = scanOfDisc(far, 9.0, 8.0, 0.2);
  c.update(far, &look);
  c.update(far, &look);
  const CellBox box = c.lastUpdateBox();
  EXPECT_FALSE(box.contains(60, 40));
  // Raytrace range 4 m and inflation 0.5 m on each side, clipped to the map.
  EXPECT_LE(box.x1 - box.x0, static_cast<int>((4.0 + 2 * 0.5) / kRes) + 82);
  EXPECT_LT((box.x1 - box.x0) * (box.y1 - box.y0), 200 * 200 / 2);
  for (int y = 25; y < 56; ++y) {
    for (int x = 45; x < 76; ++x) EXPECT_EQ(c.grid().at(x, y), before.at(x, y)) << x << ", " << y;
  }
}

TEST(CostmapBounds, IncrementalUpdatesEqualInflatingTheMergedLayersFromScratch) {
  const OccupancyGrid map = roomMap();
  CostmapDef def = CostmapDef::global();
  LayeredCostmap full(def, &map);
  def.inflation_layer = false;
  LayeredCostmap merged(def, &map);
  def.inflation_layer = true;

  struct Step {
    Pose2 robot;
    double cx, cy;  // disc obstacle
    float miss = kNoReturn;
  };
  const float kInvalid = std::nanf("");
  const std::vector<Step> steps = {
      {{3.0, 3.0, 0.0}, 4.0, 3.0},  // marks a disc
      // It moves back and only its returns are valid: the update box ends just past its old
      // front, whose inflation must still be recomputed.
      {{3.0, 3.0, 0.0}, 4.4, 3.0, kInvalid},
      {{3.0, 3.0, 0.0}, 4.0, 3.0},
      {{3.0, 3.0, 0.5}, 3.0, 4.2},    // the disc moved: its old returns are cleared
      {{3.2, 3.1, 1.0}, 3.0, 4.2},    //
      {{6.0, 6.0, 0.0}, 20.0, 20.0},  // far away, no returns
      {{2.5, 6.5, 2.0}, 4.0, 6.0},    // next to the unknown block
      {{2.5, 6.5, 2.0}, 9.0, 9.0},    //
  };
  for (const Step& s : steps) {
    const LaserScan scan = scanOfDisc(s.robot, s.cx, s.cy, 0.3, s.miss);
    full.update(s.robot, &scan);
    merged.update(s.robot, &scan);
    const double r_i = full.inscribedRadius();
    const CostGrid exact = testing::bruteForceInflation(merged.grid(), def, r_i, 0.0);
    const CostGrid farther =
        testing::bruteForceInflation(merged.grid(), def, r_i, testing::kWavefrontSlackCells);
    int differing = 0;
    for (std::size_t i = 0; i < exact.data.size(); ++i) {
      const int got = full.grid().data[i];
      ASSERT_TRUE(testing::withinWavefrontSlack(got, exact.data[i], farther.data[i]))
          << "step " << (&s - steps.data()) << " cell " << i << ": " << got << " not in ["
          << int{farther.data[i]} << ", " << int{exact.data[i]} << "]";
      differing += got != exact.data[i];
    }
    EXPECT_LT(differing, 200);
  }
}

}  // namespace
}  // namespace mrpb
