// The footprint check of the first band poses against the costmap.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "mrpb/teb/feasibility.hpp"

namespace mrpb::teb {
namespace {

// 40 x 40 cells of 0.05 m (2 m square) with a lethal wall at x in [1.0, 1.05).
struct WallMap {
  std::vector<std::uint8_t> cells = std::vector<std::uint8_t>(1600, MRPB_COST_FREE);
  WallMap() {
    for (int j = 0; j < 40; ++j) cells[j * 40 + 20] = MRPB_COST_LETHAL;
  }
  mrpb_costmap_view view() const {
    return {sizeof(mrpb_costmap_view), 40, 40, 0.05, 0.0, 0.0, cells.data()};
  }
};

TEST(Feasibility, FootprintTouchingTheWallIsInfeasible) {
  const WallMap m;
  EXPECT_TRUE(footprintFree(m.view(), {0.5, 1.0, 0.0}, 0.17));
  EXPECT_FALSE(footprintFree(m.view(), {0.9, 1.0, 0.0}, 0.17));
  EXPECT_TRUE(footprintFree(m.view(), {0.9, 1.0, 0.0}, 0.05));
  EXPECT_FALSE(footprintFree(m.view(), {-0.1, 1.0, 0.0}, 0.17));  // centre off the map
}

TEST(Feasibility, LongStepsAreInterpolated) {
  const WallMap m;
  Band b;
  b.poses = {{0.5, 1.0, 0.0}, {1.6, 1.0, 0.0}, {1.7, 1.0, 0.0}};
  b.dts = {1.0, 1.0};
  EXPECT_FALSE(bandFeasible(m.view(), b, 0.17, 5));  // the step crosses the wall
  EXPECT_TRUE(bandFeasible(m.view(), b, 0.17, 0));   // only pose 0 is checked
  b.poses = {{0.2, 0.5, 0.0}, {0.5, 0.5, 0.0}, {0.6, 0.5, 0.0}};
  EXPECT_TRUE(bandFeasible(m.view(), b, 0.17, 5));
}

TEST(Feasibility, BandPathThroughAWallIsBlockedWhereverItIs) {
  const WallMap m;
  Band b;
  // Both poses keep 0.4 m from the wall, but the step between them crosses it.
  b.poses = {{0.2, 1.0, 0.0}, {0.6, 1.0, 0.0}, {1.45, 1.2, 0.0}, {1.7, 1.2, 0.0}};
  b.dts = {1.0, 1.0, 1.0};
  EXPECT_TRUE(bandFeasible(m.view(), b, 0.17, 1));
  EXPECT_FALSE(bandPathFree(m.view(), b));
  b.poses[2] = {0.9, 1.5, 0.0};
  b.poses[3] = {0.9, 1.9, 1.5};
  EXPECT_TRUE(bandPathFree(m.view(), b));
  b.poses[3] = {-0.5, 1.9, 1.5};  // leaving the map is no crossing
  EXPECT_TRUE(bandPathFree(m.view(), b));
}

// A diagonal wall of cells (i, i) touching only at corners: a step across it between the cells
// (22, 19) and (19, 22) goes through cell (20, 20), which a Bresenham line of its end cells skips.
TEST(Feasibility, BandPathCannotSlipThroughADiagonalWall) {
  std::vector<std::uint8_t> cells(1600, MRPB_COST_FREE);
  for (int i = 0; i < 40; ++i) cells[i * 40 + i] = MRPB_COST_LETHAL;
  const mrpb_costmap_view view{sizeof(mrpb_costmap_view), 40, 40, 0.05, 0.0, 0.0, cells.data()};
  Band b;
  b.poses = {{22.5 * 0.05, 19.4 * 0.05, 0.0}, {19.5 * 0.05, 22.4 * 0.05, 0.0}};
  b.dts = {1.0};
  EXPECT_FALSE(bandPathFree(view, b));
  b.poses = {{22.5 * 0.05, 19.4 * 0.05, 0.0}, {30.5 * 0.05, 27.4 * 0.05, 0.0}};  // alongside
  EXPECT_TRUE(bandPathFree(view, b));
}

// Whether the segment a-b meets the closed square of cell (i, j) (slab test, cell units).
bool segmentMeetsCell(double ax, double ay, double bx, double by, int i, int j) {
  double t0 = 0.0, t1 = 1.0;
  const double d[2] = {bx - ax, by - ay}, a[2] = {ax, ay}, lo[2] = {1.0 * i, 1.0 * j};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (a[k] < lo[k] || a[k] > lo[k] + 1.0) return false;
      continue;
    }
    double u = (lo[k] - a[k]) / d[k], v = (lo[k] + 1.0 - a[k]) / d[k];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
  }
  return t0 <= t1;
}

TEST(Feasibility, BandPathAgreesWithAnExactSegmentCellTest) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-0.2, 2.2);  // m: also off the 2 m map
  std::bernoulli_distribution lethal(0.02);
  int blocked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<std::uint8_t> cells(1600, MRPB_COST_FREE);
    for (std::uint8_t& c : cells) c = lethal(rng) ? MRPB_COST_LETHAL : MRPB_COST_FREE;
    const mrpb_costmap_view view{sizeof(mrpb_costmap_view), 40, 40, 0.05, 0.0, 0.0, cells.data()};
    Band b;
    b.poses = {{coord(rng), coord(rng), 0.0}, {coord(rng), coord(rng), 0.0}};
    b.dts = {1.0};
    bool meets = false;
    for (int j = 0; j < 40; ++j) {
      for (int i = 0; i < 40; ++i) {
        meets = meets || (cells[j * 40 + i] == MRPB_COST_LETHAL &&
                          segmentMeetsCell(b.poses[0].x / 0.05, b.poses[0].y / 0.05,
                                           b.poses[1].x / 0.05, b.poses[1].y / 0.05, i, j));
      }
    }
    blocked += meets;
    EXPECT_EQ(bandPathFree(view, b), !meets) << "trial " << trial;
  }
  EXPECT_GT(blocked, 50);  // both outcomes are exercised
  EXPECT_LT(blocked, 250);
}

}  // namespace
}  // namespace mrpb::teb
