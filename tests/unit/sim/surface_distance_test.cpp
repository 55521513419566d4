#include "mrpb/surface_distance.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "test_grids.hpp"

namespace mrpb {
namespace {

// The distance to the nearest obstacle square by looking at every cell.
double bruteDistance(const OccupancyGrid& g, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (int y = 0; y < g.info.height; ++y) {
    for (int x = 0; x < g.info.width; ++x) {
      if (g.at(x, y) < kOccupancyOccupied) continue;
      const double x0 = g.info.origin_x + x * g.info.resolution, x1 = x0 + g.info.resolution;
      const double y0 = g.info.origin_y + y * g.info.resolution, y1 = y0 + g.info.resolution;
      best = std::min(best, std::hypot(std::max({x0 - p.x, 0.0, p.x - x1}),
                                       std::max({y0 - p.y, 0.0, p.y - y1})));
    }
  }
  return best;
}

TEST(SurfaceDistance, EqualsTheDistanceToTheNearestSquareOnRandomGrids) {
  std::mt19937 rng(7);
  for (unsigned seed = 0; seed < 6; ++seed) {
    const OccupancyGrid g = testing::randomGrid(40, 30, 0.1, 0.02 + 0.03 * seed, seed);
    const SurfaceDistance s(g);
    std::uniform_real_distribution<double> ux(g.info.origin_x - 0.5, g.info.origin_x + 4.5);
    std::uniform_real_distribution<double> uy(g.info.origin_y - 0.5, g.info.origin_y + 3.5);
    for (int k = 0; k < 300; ++k) {
      const Vec2 p{ux(rng), uy(rng)};
      Vec2 q;
      const double d = s.distance(p, q);
      ASSERT_NEAR(d, bruteDistance(g, p), 1e-12) << "seed " << seed << " at " << p.x << ", " << p.y;
      EXPECT_NEAR(std::hypot(p.x - q.x, p.y - q.y), d, 1e-12);
    }
  }
}

TEST(SurfaceDistance, MeasuresToTheCellBoundaryNotItsCentre) {
  OccupancyGrid g = testing::makeMap(20, 20, 0.05, kOccupancyFree);
  g.at(10, 10) = kOccupancyOccupied;  // the square [0.5, 0.55] x [0.5, 0.55]
  const SurfaceDistance s(g);
  EXPECT_NEAR(s.distance({0.8, 0.52}), 0.25, 1e-12);
  EXPECT_NEAR(s.distance({0.6, 0.6}), std::hypot(0.05, 0.05), 1e-12);
  EXPECT_EQ(s.distance({0.52, 0.53}), 0.0);
}

TEST(SurfaceDistance, IsInfiniteWithoutObstacles) {
  const SurfaceDistance s(testing::makeMap(10, 10, 0.1, kOccupancyFree));
  EXPECT_TRUE(std::isinf(s.distance({0.3, 0.3})));
  EXPECT_TRUE(s.segmentClear({0.0, 0.0}, {1.0, 1.0}, 5.0));
}

TEST(SurfaceDistance, SegmentClearAgreesWithDenseSampling) {
  std::mt19937 rng(11);
  const OccupancyGrid g = testing::randomGrid(50, 50, 0.1, 0.01, 3);
  const SurfaceDistance s(g);
  std::uniform_real_distribution<double> ux(-1.3, 3.7), uy(2.7, 7.7), ur(0.05, 0.4);
  int clear = 0, blocked = 0;
  for (int k = 0; k < 400; ++k) {
    const Vec2 a{ux(rng), uy(rng)}, b{ux(rng), uy(rng)};
    const double r = ur(rng);
    double min_d = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 4000; ++i) {
      const double t = i / 4000.0;
      min_d = std::min(min_d, s.distance({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}));
    }
    // Dense sampling overestimates the minimum by at most half a sample spacing.
    const double spacing = std::hypot(b.x - a.x, b.y - a.y) / 4000.0;
    if (min_d < r - spacing) {
      EXPECT_FALSE(s.segmentClear(a, b, r));
      ++blocked;
    }
    if (min_d > r + 1e-12) {
      EXPECT_TRUE(s.segmentClear(a, b, r));
      ++clear;
    }
  }
  EXPECT_GT(clear, 50);
  EXPECT_GT(blocked, 50);
}

TEST(SurfaceDistance, ConvexCornersOfAnLShape) {
  // Cells (2..4, 2) and (2, 3..4): an L whose inner corner (3, 3) is not convex.
  OccupancyGrid g = testing::makeMap(8, 8, 1.0, kOccupancyFree);
  for (int x = 2; x <= 4; ++x) g.at(x, 2) = kOccupancyOccupied;
  for (int y = 3; y <= 4; ++y) g.at(2, y) = kOccupancyOccupied;
  const SurfaceDistance s(g);
  const auto corners = s.convexCornersNear({3.5, 3.5}, {3.5, 3.5}, 10.0);
  // (x, y) and where the obstacle lies from there.
  const std::vector<std::array<double, 4>> expected = {{2, 2, 0.5, 0.5},
                                                       {2, 5, 0.5, -0.5},
                                                       {3, 5, -0.5, -0.5},
                                                       {5, 2, -0.5, 0.5},
                                                       {5, 3, -0.5, -0.5}};
  ASSERT_EQ(corners.size(), expected.size());
  for (std::size_t i = 0; i < corners.size(); ++i) {
    EXPECT_EQ(corners[i].at.x, expected[i][0]);
    EXPECT_EQ(corners[i].at.y, expected[i][1]);
    EXPECT_EQ(corners[i].inward.x, expected[i][2]);
    EXPECT_EQ(corners[i].inward.y, expected[i][3]);
  }
  // Only the ones within reach of the segment.
  EXPECT_EQ(s.convexCornersNear({5.5, 2.5}, {5.5, 3.5}, 0.6).size(), 1u);   // (5, 3)
  EXPECT_EQ(s.convexCornersNear({5.5, 2.5}, {5.5, 3.5}, 0.75).size(), 2u);  // and (5, 2)
}

TEST(SurfaceDistance, DiagonalCellsMakeOneConvexCornerAtTheirTouchingPoint) {
  OccupancyGrid g = testing::makeMap(4, 4, 1.0, kOccupancyFree);
  g.at(1, 1) = g.at(2, 2) = kOccupancyOccupied;
  const SurfaceDistance s(g);
  int at_touch = 0;
  for (const auto& c : s.convexCornersNear({2.0, 2.0}, {2.0, 2.0}, 0.1))
    at_touch += c.at.x == 2.0 && c.at.y == 2.0 && c.inward.x == 0.0 && c.inward.y == 0.0;
  EXPECT_EQ(at_touch, 1);
}

}  // namespace
}  // namespace mrpb
