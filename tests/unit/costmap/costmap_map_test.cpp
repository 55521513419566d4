// The MRPB presets over MRPB's own maps (skipped without the data).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "costmap_test_util.hpp"
#include "mrpb/costmap.hpp"
#include "mrpb/map_io.hpp"
#include "mrpb_test_data.hpp"

namespace mrpb {
namespace {

const Pose2 kOffice02Start{-12.547, 8.542, 0.0};  // map10cm/office02/config.txt, test 1

std::uint8_t staticCost(std::int8_t v) {
  if (v == kOccupancyUnknown) return kCostUnknown;
  return v >= 100 ? kCostLethal : kCostFree;
}

TEST(CostmapMap, GlobalPresetOverOffice02) {
  MRPB_REQUIRE_DATA(dir);
  const OccupancyGrid map = loadMap(dir / "maps/office02/map.yaml");
  LayeredCostmap c(CostmapDef::global(), &map);
  c.update(kOffice02Start, nullptr);
  const CostGrid& g = c.grid();
  ASSERT_EQ(g.info.width, map.info.width);
  ASSERT_EQ(g.info.height, map.info.height);
  EXPECT_DOUBLE_EQ(g.info.origin_x, map.info.origin_x);

  // Inflation over the whole map agrees with the brute-force reference of the static costs.
  CostGrid merged(g.info, 0);
  for (std::size_t i = 0; i < merged.data.size(); ++i) merged.data[i] = staticCost(map.data[i]);
  const double r_i = c.inscribedRadius();
  const CostmapDef def = CostmapDef::global();
  const CostGrid exact = testing::bruteForceInflation(merged, def, r_i, 0.0);
  const CostGrid farther =
      testing::bruteForceInflation(merged, def, r_i, testing::kWavefrontSlackCells);
  const int robot_x = g.info.worldToMapX(kOffice02Start.x);
  const int robot_y = g.info.worldToMapY(kOffice02Start.y);
  for (std::size_t i = 0; i < g.data.size(); ++i) {
    const int x = static_cast<int>(i % g.info.width);
    const int y = static_cast<int>(i / g.info.width);
    if (std::hypot(x - robot_x, y - robot_y) < 5) continue;  // footprint cleared there
    ASSERT_TRUE(testing::withinWavefrontSlack(g.data[i], exact.data[i], farther.data[i]))
        << x << ", " << y << ": " << int{g.data[i]} << " not in [" << int{farther.data[i]} << ", "
        << int{exact.data[i]} << "]";
  }

  // A scan then updates only the box around the robot.
  const LaserScan scan =
      testing::makeScan(kOffice02Start, -3 * std::numbers::pi / 4, 0.25 * std::numbers::pi / 180,
                        std::vector<float>(1081, testing::kNoReturn));
  for (int i = 0; i < 3; ++i) c.update(kOffice02Start, &scan);
  const CellBox box = c.lastUpdateBox();
  // Raytrace range (4 m) and inflation radius (0.5 m) on each side, plus cell rounding.
  EXPECT_LE(box.x1 - box.x0, 182);
  EXPECT_LE(box.y1 - box.y0, 182);
  EXPECT_LT((box.x1 - box.x0) * (box.y1 - box.y0), g.info.width * g.info.height / 10);
  EXPECT_TRUE(box.contains(robot_x, robot_y));
}

TEST(CostmapMap, LocalPresetSamplesThe10cmPrior) {
  MRPB_REQUIRE_DATA(dir);
  const OccupancyGrid prior = loadMap(dir / "map10cm/office02/map.yaml");
  LayeredCostmap c(CostmapDef::local(), &prior);
  c.update(kOffice02Start, nullptr);
  const CostGrid& g = c.grid();
  ASSERT_EQ(g.info.width, 110);
  int lethal = 0;
  for (int y = 0; y < g.info.height; ++y) {
    for (int x = 0; x < g.info.width; ++x) {
      const double wx = g.info.mapToWorldX(x);
      const double wy = g.info.mapToWorldY(y);
      if (std::hypot(wx - kOffice02Start.x, wy - kOffice02Start.y) < 0.25) continue;
      const std::uint8_t expected =
          staticCost(prior.at(prior.info.worldToMapX(wx), prior.info.worldToMapY(wy)));
      ASSERT_EQ(g.at(x, y), expected) << x << ", " << y;
      lethal += expected == kCostLethal;
    }
  }
  EXPECT_GT(lethal, 0);  // the window sees office02's walls
}

}  // namespace
}  // namespace mrpb
