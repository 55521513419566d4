// The static layer: costmap_2d's interpretValue for every case, resampling, bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "costmap_test_util.hpp"
#include "mrpb/costmap.hpp"
#include "mrpb/error.hpp"

namespace mrpb {
namespace {

using testing::makeMap;

// A 1-row map holding the values, through a static-only costmap of the same resolution.
std::vector<std::uint8_t> staticCosts(const std::vector<std::int8_t>& values, CostmapDef def) {
  OccupancyGrid map = makeMap(static_cast<int>(values.size()), 1, def.resolution, 0);
  map.data = values;
  def.obstacle_layer = false;
  def.inflation_layer = false;
  LayeredCostmap costmap(def, &map);
  costmap.update(Pose2{}, nullptr);
  return costmap.grid().data;
}

const std::vector<std::int8_t> kValues = {-1, 0, 1, 50, 64, 65, 99, 100};

TEST(CostmapStatic, TrinaryTrackingUnknown) {
  const std::vector<std::uint8_t> expected = {255, 0, 0, 0, 0, 0, 0, 254};
  EXPECT_EQ(staticCosts(kValues, CostmapDef::global()), expected);
}

TEST(CostmapStatic, UnknownBecomesFreeWhenNotTracked) {
  CostmapDef def = CostmapDef::global();
  def.track_unknown_space = false;
  const std::vector<std::uint8_t> expected = {0, 0, 0, 0, 0, 0, 0, 254};
  EXPECT_EQ(staticCosts(kValues, def), expected);
}

TEST(CostmapStatic, ScaledWhenNotTrinary) {
  CostmapDef def = CostmapDef::global();
  def.trinary = false;
  // floor(254 v / 100): 1 -> 2.54, 50 -> 127, 64 -> 162.56, 65 -> 165.1, 99 -> 251.46.
  const std::vector<std::uint8_t> expected = {255, 0, 2, 127, 162, 165, 251, 254};
  EXPECT_EQ(staticCosts(kValues, def), expected);
}

TEST(CostmapStatic, LethalThreshold) {
  CostmapDef def = CostmapDef::global();
  def.trinary = false;
  def.lethal_threshold = 65;
  // Below 65: floor(254 v / 65): 1 -> 3.9, 50 -> 195.4, 64 -> 250.09.
  const std::vector<std::uint8_t> expected = {255, 0, 3, 195, 250, 254, 254, 254};
  EXPECT_EQ(staticCosts(kValues, def), expected);
}

TEST(CostmapStatic, RejectsValuesOutsideOccupancyRange) {
  // The first bad cell is named, with its value.
  EXPECT_THAT(
      [] {
        staticCosts({0, 100, -2, 101}, CostmapDef::global());
      },
      ::testing::ThrowsMessage<Error>(::testing::HasSubstr("cell 2 holds -2")));
  EXPECT_THAT([] { staticCosts({101}, CostmapDef::global()); },
              ::testing::ThrowsMessage<Error>(::testing::HasSubstr("cell 0 holds 101")));
}

TEST(CostmapStatic, RejectsMissingMapAndBadDef) {
  EXPECT_THROW(LayeredCostmap(CostmapDef::global(), nullptr), Error);
  EXPECT_THROW(LayeredCostmap(CostmapDef::local(), nullptr), Error);  // static layer needs it
  CostmapDef def = CostmapDef::global();
  def.resolution = 0.0;
  const OccupancyGrid map = makeMap(4, 4, 0.05, 0);
  EXPECT_THROW(LayeredCostmap(def, &map), Error);
}

TEST(CostmapStatic, FixedCostmapTakesTheMapExtent) {
  const OccupancyGrid map = makeMap(40, 30, 0.05, 0, -1.0, 2.0);
  CostmapDef def = CostmapDef::global();
  const LayeredCostmap costmap(def, &map);
  EXPECT_EQ(costmap.grid().info.width, 40);
  EXPECT_EQ(costmap.grid().info.height, 30);
  EXPECT_DOUBLE_EQ(costmap.grid().info.origin_x, -1.0);
  EXPECT_DOUBLE_EQ(costmap.grid().info.origin_y, 2.0);
}

TEST(CostmapStatic, ResamplesACoarserMapByCellCentre) {
  // 0.1 m map, 0.05 m costmap: every map cell covers 2 x 2 costmap cells.
  OccupancyGrid map = makeMap(3, 2, 0.1, 0, 1.0, 1.0);
  map.at(1, 0) = 100;
  map.at(2, 1) = -1;
  CostmapDef def = CostmapDef::global();
  def.obstacle_layer = false;
  def.inflation_layer = false;
  LayeredCostmap costmap(def, &map);
  costmap.update(Pose2{}, nullptr);
  const CostGrid& g = costmap.grid();
  ASSERT_EQ(g.info.width, 6);
  ASSERT_EQ(g.info.height, 4);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 6; ++x) {
      const std::uint8_t expected = (x / 2 == 1 && y / 2 == 0)   ? 254
                                    : (x / 2 == 2 && y / 2 == 1) ? 255
                                                                 : 0;
      EXPECT_EQ(g.at(x, y), expected) << "cell " << x << ", " << y;
    }
  }
}

}  // namespace
}  // namespace mrpb
