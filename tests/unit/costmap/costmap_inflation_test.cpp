// The inflation layer against C(d) and against a brute-force nearest-obstacle reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "costmap_test_util.hpp"
#include "mrpb/costmap.hpp"

namespace mrpb {
namespace {

using testing::makeMap;

constexpr double kRes = 0.05;

CostmapDef inflationOnly() {
  CostmapDef def = CostmapDef::global();
  def.obstacle_layer = false;
  return def;
}

LayeredCostmap inflated(const OccupancyGrid& map, const CostmapDef& def = inflationOnly()) {
  LayeredCostmap c(def, &map);
  c.update(Pose2{}, nullptr);
  return c;
}

int expectedCost(double d_cells, double inscribed, const CostmapDef& def) {
  return testing::specInflationCost(d_cells, def, inscribed);
}

TEST(CostmapInflation, InscribedRadiusOfThePadded16Gon) {
  const OccupancyGrid map = makeMap(4, 4, kRes, 0);
  const LayeredCostmap c(CostmapDef::global(), &map);
  // Vertices of r = 0.17 pushed out by 0.01 per axis; the nearest edges are the ones next to
  // the axes, at 0.17644818 m.
  EXPECT_NEAR(c.inscribedRadius(), 0.17644818243903393, 1e-12);
}

TEST(CostmapInflation, CostsAtKnownDistances) {
  OccupancyGrid map = makeMap(61, 61, kRes, 0);
  map.at(30, 30) = 100;
  const LayeredCostmap c = inflated(map);
  const CostGrid& g = c.grid();
  EXPECT_EQ(g.at(30, 30), 254);
  EXPECT_EQ(g.at(33, 30), 253);  // 0.15 m <= r_i
  EXPECT_EQ(g.at(32, 32), 253);  // 0.1414 m
  EXPECT_EQ(g.at(34, 30), 199);  // 252 exp(-10 (0.20 - 0.17645)) = 199.12
  EXPECT_EQ(g.at(35, 30), 120);  // 0.25 m: 120.77
  EXPECT_EQ(g.at(30, 24), 73);   // 0.30 m: 73.25
  EXPECT_EQ(g.at(22, 30), 26);   // 0.40 m: 26.95
  EXPECT_EQ(g.at(30, 40), 9);    // 0.50 m = inflation radius: 9.91
  EXPECT_EQ(g.at(40, 31), 0);    // 10.05 cells, beyond the radius
  EXPECT_EQ(g.at(50, 50), 0);
}

TEST(CostmapInflation, SingleObstacleMatchesTheFormulaEverywhere) {
  OccupancyGrid map = makeMap(61, 61, kRes, 0);
  map.at(30, 30) = 100;
  const LayeredCostmap c = inflated(map);
  for (int y = 0; y < 61; ++y) {
    for (int x = 0; x < 61; ++x) {
      const double d = std::hypot(x - 30, y - 30);
      EXPECT_EQ(c.grid().at(x, y), expectedCost(d, c.inscribedRadius(), inflationOnly()))
          << x << ", " << y;
    }
  }
}

TEST(CostmapInflation, ManyObstaclesAgreeWithBruteForce) {
  OccupancyGrid map = makeMap(80, 80, kRes, 0);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> cell(0, 79);
  for (int i = 0; i < 40; ++i) map.at(cell(rng), cell(rng)) = 100;
  for (int x = 10; x < 70; ++x) map.at(x, 40) = 100;  // a wall
  std::vector<std::pair<int, int>> obstacles;
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 80; ++x) {
      if (map.at(x, y) == 100) obstacles.emplace_back(x, y);
    }
  }
  const LayeredCostmap c = inflated(map);
  int differing = 0;
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 80; ++x) {
      double best = std::numeric_limits<double>::infinity();
      for (const auto& [ox, oy] : obstacles) best = std::min(best, std::hypot(x - ox, y - oy));
      const int exact = expectedCost(best, c.inscribedRadius(), inflationOnly());
      const int farther =
          expectedCost(best + testing::kWavefrontSlackCells, c.inscribedRadius(), inflationOnly());
      const int got = c.grid().at(x, y);
      EXPECT_LE(got, exact) << x << ", " << y;
      EXPECT_GE(got, farther) << x << ", " << y;
      differing += got != exact;
    }
  }
  EXPECT_LT(differing, 80 * 80 / 100);
}

TEST(CostmapInflation, UnknownCellsTakeOnlyInscribedCosts) {
  OccupancyGrid map = makeMap(41, 41, kRes, kOccupancyUnknown);
  map.at(20, 20) = 100;
  const LayeredCostmap c = inflated(map);
  EXPECT_EQ(c.grid().at(20, 20), 254);
  EXPECT_EQ(c.grid().at(23, 20), 253);
  EXPECT_EQ(c.grid().at(24, 20), 255);  // C = 199 < 253 leaves unknown unknown
  EXPECT_EQ(c.grid().at(35, 20), 255);
}

TEST(CostmapInflation, InflateUnknownWritesEveryPositiveCost) {
  OccupancyGrid map = makeMap(41, 41, kRes, kOccupancyUnknown);
  map.at(20, 20) = 100;
  CostmapDef def = inflationOnly();
  def.inflate_unknown = true;
  const LayeredCostmap c = inflated(map, def);
  EXPECT_EQ(c.grid().at(23, 20), 253);
  EXPECT_EQ(c.grid().at(24, 20), 199);
  EXPECT_EQ(c.grid().at(30, 20), 9);
  EXPECT_EQ(c.grid().at(31, 20), 255);  // beyond the radius: C = 0 is not written
}

TEST(CostmapInflation, InflationNeverLowersACost) {
  OccupancyGrid map = makeMap(41, 41, kRes, 0);
  map.at(20, 20) = 100;
  map.at(25, 20) = 100;
  const LayeredCostmap c = inflated(map);
  EXPECT_EQ(c.grid().at(25, 20), 254);
  EXPECT_EQ(c.grid().at(22, 20), 253);
  EXPECT_EQ(c.grid().at(23, 20), 253);
}

TEST(CostmapInflation, ScalingFactorAndRadiusChangeTheDecay) {
  OccupancyGrid map = makeMap(61, 61, kRes, 0);
  map.at(30, 30) = 100;
  CostmapDef def = inflationOnly();
  def.cost_scaling_factor = 3.0;
  def.inflation_radius = 0.55;  // 11 cells
  const LayeredCostmap c = inflated(map, def);
  for (int x = 30; x < 61; ++x) {
    EXPECT_EQ(c.grid().at(x, 30), expectedCost(x - 30, c.inscribedRadius(), def)) << x;
  }
  EXPECT_EQ(c.grid().at(41, 30), 82);  // 252 exp(-3 (0.55 - 0.17645)) = 82.17
  EXPECT_EQ(c.grid().at(42, 30), 0);
}

}  // namespace
}  // namespace mrpb
