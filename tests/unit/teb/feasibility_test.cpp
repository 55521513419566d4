// The footprint check of the first band poses against the costmap.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace mrpb::teb
