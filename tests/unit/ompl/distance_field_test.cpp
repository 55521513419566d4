#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "mrpb/ompl_local/clearance_checker.hpp"
#include "mrpb/plugin/distance_field.hpp"

namespace mrpb::ompl_local {
namespace {

struct Grid {
  int w, h;
  double res = 0.1;
  std::vector<std::uint8_t> cells;
  mrpb_costmap_view view() const {
    return {sizeof(mrpb_costmap_view),
            std::uint32_t(w),
            std::uint32_t(h),
            res,
            -1.0,
            2.0,
            cells.data()};
  }
};

Grid randomGrid(int w, int h, unsigned seed, double p_lethal, double p_unknown) {
  Grid g{w, h, 0.1, std::vector<std::uint8_t>(std::size_t(w) * h, 0)};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (auto& c : g.cells) {
    const double r = u(rng);
    c = r < p_lethal ? 254 : r < p_lethal + p_unknown ? 255 : static_cast<std::uint8_t>(r * 200);
  }
  return g;
}

double bruteForce(const Grid& g, int x, int y, bool unknown_is_obstacle) {
  double best = 1e300;
  for (int j = 0; j < g.h; ++j) {
    for (int i = 0; i < g.w; ++i) {
      const std::uint8_t c = g.cells[std::size_t(j) * g.w + i];
      if (c == 254 || (c == 255 && unknown_is_obstacle)) {
        best = std::min(best, std::hypot(i - x, j - y) * g.res);
      }
    }
  }
  return best;
}

TEST(DistanceField, MatchesBruteForceOnRandomGrids) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    for (bool unknown : {true, false}) {
      const Grid g = randomGrid(23 + seed, 17 + 2 * seed, seed, 0.02 * seed, 0.03);
      DistanceField f;
      f.build(g.view(), {254, unknown});
      for (int y = 0; y < g.h; ++y) {
        for (int x = 0; x < g.w; ++x) {
          const double expected = bruteForce(g, x, y, unknown);
          if (expected > 1e100) {
            EXPECT_GT(f.cellDistance(x, y), 1e8);
          } else {
            ASSERT_NEAR(f.cellDistance(x, y), expected, 1e-9) << seed << " " << x << "," << y;
          }
        }
      }
    }
  }
}

TEST(DistanceField, SingleObstacleAndThreshold) {
  Grid g{9, 5, 0.1, std::vector<std::uint8_t>(45, 0)};
  g.cells[2 * 9 + 4] = 200;  // below the default threshold: free
  DistanceField f;
  f.build(g.view(), {});
  EXPECT_GT(f.cellDistance(0, 0), 1e8);
  f.build(g.view(), {200, true});
  EXPECT_DOUBLE_EQ(f.cellDistance(4, 2), 0.0);
  EXPECT_NEAR(f.cellDistance(0, 0), std::hypot(4, 2) * 0.1, 1e-12);
  EXPECT_NEAR(f.cellDistance(8, 4), std::hypot(4, 2) * 0.1, 1e-12);
}

TEST(DistanceField, ClearanceInterpolatesCellCentresLessHalfADiagonal) {
  Grid g{9, 5, 0.1, std::vector<std::uint8_t>(45, 0)};
  g.cells[2 * 9 + 4] = 254;
  DistanceField f;
  f.build(g.view(), {});
  // Cell (mx, my) has its centre at (-1 + (mx + 0.5) * 0.1, 2 + (my + 0.5) * 0.1).
  auto cx = [](int mx) { return -1.0 + (mx + 0.5) * 0.1; };
  auto cy = [](int my) { return 2.0 + (my + 0.5) * 0.1; };
  const double half_diagonal = 0.1 * std::sqrt(0.5);
  EXPECT_NEAR(f.clearance(cx(6), cy(2)), 0.2 - half_diagonal, 1e-12);
  EXPECT_NEAR(f.clearance(0.5 * (cx(6) + cx(7)), cy(2)), 0.25 - half_diagonal, 1e-12);
  const double mid = 0.5 * (f.cellDistance(6, 2) + f.cellDistance(6, 3));
  EXPECT_NEAR(f.clearance(cx(6), 0.5 * (cy(2) + cy(3))), mid - half_diagonal, 1e-12);
  EXPECT_EQ(f.clearance(-1.01, 2.2), 0.0);  // off the map
}

// The robot is safe where the clearance says so: it overstates the distance to the nearest
// obstacle cell's square by at most a fifth of a cell (the interpolation's own error; 1 cm on
// 0.05 m cells, within the 2 cm clearance margin), on random grids of both MRPB resolutions.
TEST(DistanceField, ClearanceNeverOverstatesTheDistanceToTheObstacleSquares) {
  std::mt19937 rng(8);
  for (const double res : {0.05, 0.1}) {
    const Grid g = randomGrid(40, 30, res > 0.07 ? 6 : 5, 0.03, 0.0);
    Grid scaled = g;
    DistanceField f;
    mrpb_costmap_view view = scaled.view();
    view.resolution = res;
    f.build(view, {});
    std::uniform_real_distribution<double> ux(view.origin_x, view.origin_x + 40 * res),
        uy(view.origin_y, view.origin_y + 30 * res);
    double worst = 0.0;  // how much less than the exact distance
    for (int i = 0; i < 3000; ++i) {
      const double x = ux(rng), y = uy(rng);
      double exact = 1e9;
      for (int my = 0; my < 30; ++my)
        for (int mx = 0; mx < 40; ++mx) {
          if (g.cells[std::size_t(my) * 40 + mx] < 254) continue;
          const double x0 = view.origin_x + mx * res, y0 = view.origin_y + my * res;
          exact = std::min(exact, std::hypot(std::max({x0 - x, 0.0, x - x0 - res}),
                                             std::max({y0 - y, 0.0, y - y0 - res})));
        }
      ASSERT_LE(f.clearance(x, y), exact + 0.2 * res) << res << " at " << x << ", " << y;
      worst = std::max(worst, exact - f.clearance(x, y));
    }
    EXPECT_LT(worst, 0.8 * res) << "close to the distance, not a vacuous bound";
  }
}

TEST(ClearanceChecker, AgreesWithTheFieldAndChecksSegments) {
  const Grid g = randomGrid(40, 30, 11, 0.01, 0.0);
  DistanceField f;
  f.build(g.view(), {});
  const ClearanceChecker checker(f, 0.25);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(-1.0, 3.0), uy(2.0, 5.0);
  int valid = 0;
  for (int i = 0; i < 2000; ++i) {
    const double x = ux(rng), y = uy(rng);
    const bool expected = f.clearance(x, y) >= 0.25;
    ASSERT_EQ(checker.isValid(x, y), expected);
    valid += expected;
  }
  EXPECT_GT(valid, 0);
  EXPECT_LT(valid, 2000);
  // A segment is valid exactly when all its samples at the step are.
  for (int i = 0; i < 300; ++i) {
    const double ax = ux(rng), ay = uy(rng), bx = ux(rng), by = uy(rng);
    bool all = true;
    const int n = std::max(1, int(std::ceil(std::hypot(bx - ax, by - ay) / 0.05)));
    for (int k = 0; k <= n; ++k)
      all = all && checker.isValid(ax + (bx - ax) * k / n, ay + (by - ay) * k / n);
    ASSERT_EQ(checker.isSegmentValid(ax, ay, bx, by, 0.05), all);
  }
}

}  // namespace
}  // namespace mrpb::ompl_local
