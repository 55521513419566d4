#include "mrpb/distance_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "mrpb/map_io.hpp"
#include "mrpb_test_data.hpp"
#include "synthetic_grids.hpp"

namespace mrpb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Grid<std::uint8_t> randomObstacles(int width, int height, double density, std::uint32_t seed) {
  GridInfo info;
  info.width = width;
  info.height = height;
  Grid<std::uint8_t> g(info, 0);
  std::mt19937 rng(seed);
  std::bernoulli_distribution obstacle(density);
  for (auto& c : g.data) c = obstacle(rng) ? 1 : 0;
  return g;
}

double bruteForceSquared(const Grid<std::uint8_t>& g, int mx, int my) {
  double best = kInf;
  for (int oy = 0; oy < g.info.height; ++oy) {
    for (int ox = 0; ox < g.info.width; ++ox) {
      if (g.at(ox, oy) == 0) continue;
      const double dx = mx - ox;
      const double dy = my - oy;
      best = std::min(best, dx * dx + dy * dy);
    }
  }
  return best;
}

TEST(SquaredDistanceTransform, EqualsBruteForceOnRandomGrids) {
  const int sizes[][2] = {{1, 1}, {1, 9}, {9, 1}, {2, 3}, {13, 17}, {40, 31}, {64, 5}};
  const double densities[] = {0.0, 0.002, 0.02, 0.1, 0.5, 0.95, 1.0};
  std::uint32_t seed = 1;
  for (const auto& size : sizes) {
    for (const double density : densities) {
      const Grid<std::uint8_t> g = randomObstacles(size[0], size[1], density, seed++);
      const Grid<double> d = squaredDistanceTransform(g);
      ASSERT_EQ(d.data.size(), g.data.size());
      for (int my = 0; my < g.info.height; ++my) {
        for (int mx = 0; mx < g.info.width; ++mx) {
          ASSERT_EQ(d.at(mx, my), bruteForceSquared(g, mx, my))
              << size[0] << "x" << size[1] << " density " << density << " at " << mx << "," << my;
        }
      }
    }
  }
}

TEST(SquaredDistanceTransform, SingleObstacleGivesSquaredOffsets) {
  GridInfo info;
  info.width = 5;
  info.height = 4;
  Grid<std::uint8_t> g(info, 0);
  g.at(1, 2) = 1;
  const Grid<double> d = squaredDistanceTransform(g);
  EXPECT_EQ(d.at(1, 2), 0.0);
  EXPECT_EQ(d.at(4, 0), 9.0 + 4.0);
  EXPECT_EQ(d.at(0, 3), 1.0 + 1.0);
}

OccupancyGrid wallMap(int width, int height, double res) {
  OccupancyGrid map = testing::makeMap(width, height, res, kOccupancyFree, -1.25, 2.0);
  for (int my = 0; my < height; ++my) map.at(0, my) = kOccupancyOccupied;
  return map;
}

TEST(DistanceField, ObstaclesAreOccupied100AndUnknownIsFree) {
  GridInfo info;
  info.width = 4;
  info.height = 1;
  info.resolution = 0.5;
  OccupancyGrid map(info, kOccupancyUnknown);
  map.at(0, 0) = 99;
  map.at(3, 0) = kOccupancyOccupied;
  const DistanceField field(map);
  EXPECT_EQ(field.cellDistance(0, 0), 1.5);
  EXPECT_EQ(field.cellDistance(1, 0), 1.0);
  EXPECT_EQ(field.cellDistance(3, 0), 0.0);
}

TEST(DistanceField, NoObstacleIsInfiniteEverywhere) {
  GridInfo info;
  info.width = 3;
  info.height = 3;
  const DistanceField field(OccupancyGrid(info, kOccupancyUnknown));
  EXPECT_FALSE(field.hasObstacle());
  EXPECT_EQ(field.cellDistance(1, 1), kInf);
  EXPECT_EQ(field.distance(0.07, 0.07), kInf);
  EXPECT_EQ(field.distance(-10.0, 3.0), kInf);
}

TEST(DistanceField, InterpolationReproducesCellCentres) {
  const Grid<std::uint8_t> obstacles = randomObstacles(23, 19, 0.05, 77);
  GridInfo info = obstacles.info;
  info.resolution = 0.05;
  info.origin_x = -15.0;
  info.origin_y = -7.3;
  OccupancyGrid map(info, kOccupancyFree);
  for (std::size_t i = 0; i < map.data.size(); ++i) {
    if (obstacles.data[i] != 0) map.data[i] = kOccupancyOccupied;
  }
  const DistanceField field(map);
  for (int my = 0; my < info.height; ++my) {
    for (int mx = 0; mx < info.width; ++mx) {
      const double expected = std::sqrt(bruteForceSquared(obstacles, mx, my)) * info.resolution;
      EXPECT_DOUBLE_EQ(field.cellDistance(mx, my), expected);
      EXPECT_NEAR(field.distance(info.mapToWorldX(mx), info.mapToWorldY(my)), expected, 1e-9);
    }
  }
}

TEST(DistanceField, WallGivesLinearMonotoneContinuousProfile) {
  const double res = 0.1;
  const DistanceField field(wallMap(20, 6, res));
  const GridInfo& g = field.info();
  const double y = g.mapToWorldY(3) + 0.037;
  // Right of the wall cell centres the profile is linear, and the border extension keeps it so.
  for (double x = g.mapToWorldX(0); x <= g.origin_x + g.sizeX(); x += 0.013) {
    EXPECT_NEAR(field.distance(x, y), x - g.mapToWorldX(0), 1e-12) << x;
  }
  double previous = field.distance(g.origin_x, y);
  const double step = 0.001;
  for (double x = g.origin_x + step; x <= g.origin_x + g.sizeX(); x += step) {
    const double d = field.distance(x, y);
    EXPECT_GE(d, previous - 1e-12) << x;
    EXPECT_LE(d - previous, step * (1.0 + 1e-9)) << x;
    previous = d;
  }
}

TEST(DistanceField, OffTheMapAddsTheDistanceToTheMap) {
  const DistanceField field(wallMap(10, 10, 0.1));
  const GridInfo& g = field.info();
  const double y = g.mapToWorldY(4);
  const double right = g.origin_x + g.sizeX();
  EXPECT_NEAR(field.distance(right + 2.0, y), field.distance(right, y) + 2.0, 1e-12);
  EXPECT_NEAR(field.distance(right + 3.0, g.origin_y - 4.0),
              field.distance(right, g.origin_y) + 5.0, 1e-12);
  EXPECT_NEAR(field.distance(g.origin_x - 1.0, y), 1.0, 1e-12);
}

TEST(DistanceField, Office02MatchesBruteForceAtSampledCells) {
  MRPB_REQUIRE_DATA(data);
  const OccupancyGrid map = loadMap(data / "maps/office02/map.yaml");
  const DistanceField field(map);
  std::vector<std::pair<int, int>> obstacles;
  for (int my = 0; my < map.info.height; ++my) {
    for (int mx = 0; mx < map.info.width; ++mx) {
      if (map.at(mx, my) >= kOccupancyOccupied) obstacles.emplace_back(mx, my);
    }
  }
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> cell(0, map.info.width - 1);
  for (int k = 0; k < 200; ++k) {
    const int mx = cell(rng);
    const int my = cell(rng);
    double best = kInf;
    for (const auto& [ox, oy] : obstacles) {
      best = std::min(best, std::hypot(mx - ox, my - oy));
    }
    EXPECT_NEAR(field.cellDistance(mx, my), best * map.info.resolution, 1e-12);
  }
}

}  // namespace
}  // namespace mrpb
