#include "mrpb/global_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "mrpb/error.hpp"
#include "planner_test_grids.hpp"

namespace mrpb {
namespace {

using testing::cellPose;
using testing::costAt;
using testing::fillRect;
using testing::freeGrid;

bool lethalForPlanner(std::uint8_t c) { return c >= kCostInscribed; }

void expectSafe(const CostGrid& g, const std::vector<Pose2>& plan) {
  for (std::size_t i = 0; i < plan.size(); ++i) {
    ASSERT_FALSE(lethalForPlanner(costAt(g, plan[i])))
        << "pose " << i << " at (" << plan[i].x << ", " << plan[i].y << ") has cost "
        << int(costAt(g, plan[i]));
  }
}

void expectEndpoints(const std::vector<Pose2>& plan, const Pose2& start, const Pose2& goal) {
  ASSERT_GE(plan.size(), 2u);
  EXPECT_DOUBLE_EQ(plan.front().x, start.x);
  EXPECT_DOUBLE_EQ(plan.front().y, start.y);
  EXPECT_DOUBLE_EQ(plan.back().x, goal.x);
  EXPECT_DOUBLE_EQ(plan.back().y, goal.y);
  EXPECT_DOUBLE_EQ(plan.back().theta, goal.theta);
}

TEST(GlobalPlannerPotential, QuadraticApproximatesEuclideanDistance) {
  const CostGrid g = freeGrid(161, 161, 1.0);
  GlobalPlanner planner;
  std::vector<Pose2> plan;
  ASSERT_TRUE(planner.makePlan(g, cellPose(g, 80, 80), cellPose(g, 2, 2), plan));
  const std::vector<float>& pot = planner.potential();
  int checked = 0;
  for (int y = 0; y < 161; ++y) {
    for (int x = 0; x < 161; ++x) {
      const double d = std::hypot(x - 80, y - 80);
      if (d < 10.0 || d > 60.0) continue;
      const double p = pot[g.info.index(x, y)] / 50.0;  // in cells
      EXPECT_NEAR(p, d, 0.04 * d + 1.0) << "cell " << x << ", " << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 10000);
}

// 4-connected sums give the Manhattan distance from the bilinear start seeds, exactly.
TEST(GlobalPlannerPotential, LinearUpdateGivesManhattanDistanceFromSeeds) {
  const CostGrid g = freeGrid(81, 81, 1.0);
  GlobalPlannerDef def;
  def.use_quadratic = false;
  GlobalPlanner planner(def);
  std::vector<Pose2> plan;
  // Start at (40.5 + 0.25, 40.5 + 0.5) world: offsets dx 0.25, dy 0.5 in cell 40, 40.
  const Pose2 start{40.75, 41.0, 0.0};
  ASSERT_TRUE(planner.makePlan(g, start, cellPose(g, 1, 1), plan));
  const double dx = 0.25, dy = 0.5;
  const double seeds[4][3] = {{40, 40, 100 * dx * dy},
                              {41, 40, 100 * (1 - dx) * dy},
                              {40, 41, 100 * dx * (1 - dy)},
                              {41, 41, 100 * (1 - dx) * (1 - dy)}};
  for (int y = 20; y <= 60; ++y) {
    for (int x = 20; x <= 60; ++x) {
      double expected = 1e300;
      for (const auto& s : seeds) {
        expected = std::min(expected, s[2] + 50.0 * (std::abs(x - s[0]) + std::abs(y - s[1])));
      }
      EXPECT_FLOAT_EQ(planner.potential()[g.info.index(x, y)], static_cast<float>(expected))
          << "cell " << x << ", " << y;
    }
  }
}

TEST(GlobalPlanner, GoesAroundAWall) {
  CostGrid g = freeGrid(60, 40, 0.1, -1.0, -2.0);
  fillRect(g, 29, 0, 31, 30, kCostLethal);
  const Pose2 start = cellPose(g, 10, 5), goal = cellPose(g, 50, 5, 0.3);
  GlobalPlanner planner;
  std::vector<Pose2> plan;
  ASSERT_TRUE(planner.makePlan(g, start, goal, plan)) << planner.lastFailure();
  expectEndpoints(plan, start, goal);
  expectSafe(g, plan);
  double top = -1e9;
  for (const Pose2& p : plan) top = std::max(top, p.y);
  EXPECT_GE(g.info.worldToMapY(top), 30);
  EXPECT_TRUE(planner.lastFailure().empty());
}

TEST(GlobalPlanner, GoesThroughAGap) {
  CostGrid g = freeGrid(60, 40, 0.1);
  fillRect(g, 29, 0, 31, 18, kCostLethal);
  fillRect(g, 29, 22, 31, 40, kCostLethal);
  const Pose2 start = cellPose(g, 10, 32), goal = cellPose(g, 50, 6);
  GlobalPlanner planner;
  std::vector<Pose2> plan;
  ASSERT_TRUE(planner.makePlan(g, start, goal, plan)) << planner.lastFailure();
  expectEndpoints(plan, start, goal);
  int in_wall_column = 0;
  for (const Pose2& p : plan) {
    const int x = g.info.worldToMapX(p.x), y = g.info.worldToMapY(p.y);
    if (x < 29 || x > 30) continue;
    ++in_wall_column;
    EXPECT_GE(y, 18);
    EXPECT_LT(y, 22);
  }
  EXPECT_GE(in_wall_column, 2);
}

TEST(GlobalPlanner, NoPlanToAnEnclosedGoal) {
  CostGrid g = freeGrid(50, 50, 0.05);
  fillRect(g, 30, 30, 41, 41, kCostLethal);
  fillRect(g, 32, 32, 39, 39, kCostFree);
  GlobalPlanner planner;
  std::vector<Pose2> plan{Pose2{}};
  EXPECT_FALSE(planner.makePlan(g, cellPose(g, 5, 5), cellPose(g, 35, 35), plan));
  EXPECT_TRUE(plan.empty());
  EXPECT_FALSE(planner.lastFailure().empty());
  // The start is enclosed instead.
  EXPECT_FALSE(planner.makePlan(g, cellPose(g, 35, 35), cellPose(g, 5, 5), plan));
}

TEST(GlobalPlanner, NoPlanToALethalOrInscribedGoal) {
  CostGrid g = freeGrid(50, 50, 0.05);
  g.at(40, 40) = kCostLethal;
  g.at(10, 40) = kCostInscribed;
  g.at(40, 10) = 252;
  GlobalPlanner planner;
  std::vector<Pose2> plan;
  for (const auto& [x, y] : {std::pair{40, 40}, {10, 40}, {40, 10}}) {
    EXPECT_FALSE(planner.makePlan(g, cellPose(g, 5, 5), cellPose(g, x, y), plan)) << x << y;
  }
  EXPECT_TRUE(planner.makePlan(g, cellPose(g, 5, 5), cellPose(g, 40, 41), plan));
}

TEST(GlobalPlanner, ToleranceFindsTheNearestReachablePoint) {
  CostGrid g = freeGrid(60, 60, 0.1);
  fillRect(g, 30, 0, 60, 60, kCostLethal);  // everything from x = 3.0 m on
  GlobalPlannerDef def;
  def.default_tolerance = 0.35;
  GlobalPlanner planner(def);
  std::vector<Pose2> plan;
  const Pose2 goal{3.12, 2.05, 1.0};  // in cell 31: the nearest free sample is 0.2 m left
  ASSERT_TRUE(planner.makePlan(g, cellPose(g, 5, 20), goal, plan)) << planner.lastFailure();
  EXPECT_NEAR(plan.back().x, goal.x - 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(plan.back().y, goal.y);
  EXPECT_DOUBLE_EQ(plan.back().theta, goal.theta);
  expectSafe(g, plan);
  // Out of reach of the tolerance.
  EXPECT_FALSE(planner.makePlan(g, cellPose(g, 5, 20), Pose2{3.55, 2.05, 0.0}, plan));
}

TEST(GlobalPlanner, StartEqualsGoal) {
  const CostGrid g = freeGrid(30, 30, 0.05);
  const Pose2 p{0.73, 0.61, 2.0};
  GlobalPlanner planner;
  std::vector<Pose2> plan;
  ASSERT_TRUE(planner.makePlan(g, p, p, plan)) << planner.lastFailure();
  ASSERT_EQ(plan.size(), 2u);
  for (const Pose2& q : plan) {
    EXPECT_DOUBLE_EQ(q.x, p.x);
    EXPECT_DOUBLE_EQ(q.y, p.y);
    EXPECT_DOUBLE_EQ(q.theta, p.theta);
  }
}

// The descent must end at the start wherever it lies in its cell (a 0.01-cell sweep), also on
// the map's inner edge, where global_planner's bilinear seeds can tie at 0 and its descent
// oscillates without getting within half a cell of the start.
class StartOffsets : public ::testing::TestWithParam<bool> {};

TEST_P(StartOffsets, DescentReachesTheStart) {
  const CostGrid g = freeGrid(30, 8, 1.0);
  GlobalPlannerDef def;
  def.use_grid_path = GetParam();
  GlobalPlanner planner(def);
  std::vector<Pose2> plan;
  for (const int sy : {1, 3}) {
    for (int ix = 0; ix < 100; ++ix) {
      for (int iy = 0; iy < 100; ++iy) {
        const Pose2 start{20.005 + ix * 0.01, sy + 0.005 + iy * 0.01, 0.0};
        for (const Pose2& goal : {cellPose(g, 5, 2), cellPose(g, 20, 6)}) {
          ASSERT_TRUE(planner.makePlan(g, start, goal, plan))
              << start.x << ", " << start.y << ": " << planner.lastFailure();
          ASSERT_EQ(plan.front().x, start.x);
          ASSERT_EQ(plan.front().y, start.y);
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(GlobalPlanner, StartOffsets, ::testing::Bool(),
                         [](const auto& p) { return p.param ? "GridPath" : "GradientPath"; });

TEST(GlobalPlanner, StartOrGoalOffTheInnerCells) {
  const CostGrid g = freeGrid(30, 30, 0.1);
  GlobalPlanner planner;
  std::vector<Pose2> plan;
  EXPECT_FALSE(planner.makePlan(g, {-0.5, 1.0, 0.0}, {1.0, 1.0, 0.0}, plan));
  EXPECT_FALSE(planner.makePlan(g, {1.0, 1.0, 0.0}, {2.95, 1.0, 0.0}, plan));  // outer ring
  EXPECT_FALSE(planner.makePlan(g, {NAN, 1.0, 0.0}, {1.0, 1.0, 0.0}, plan));
  EXPECT_TRUE(plan.empty());
}

TEST(GlobalPlanner, UnknownCellsAllowedOrNot) {
  CostGrid g = freeGrid(60, 40, 0.05);
  fillRect(g, 25, 0, 35, 40, kCostUnknown);
  const Pose2 start = cellPose(g, 10, 20), goal = cellPose(g, 50, 20);
  std::vector<Pose2> plan;
  GlobalPlanner allowing;
  ASSERT_TRUE(allowing.makePlan(g, start, goal, plan)) << allowing.lastFailure();
  int unknown = 0;
  for (const Pose2& p : plan) unknown += costAt(g, p) == kCostUnknown;
  EXPECT_GT(unknown, 10);
  GlobalPlannerDef def;
  def.allow_unknown = false;
  GlobalPlanner refusing(def);
  EXPECT_FALSE(refusing.makePlan(g, start, goal, plan));
}

TEST(GlobalPlanner, UnknownCostsMoreThanADetour) {
  CostGrid g = freeGrid(60, 60, 0.05);
  fillRect(g, 25, 0, 35, 50, kCostUnknown);  // free detour above y = 50
  GlobalPlanner planner;
  std::vector<Pose2> plan;
  ASSERT_TRUE(planner.makePlan(g, cellPose(g, 10, 30), cellPose(g, 50, 30), plan));
  for (const Pose2& p : plan) EXPECT_NE(costAt(g, p), kCostUnknown);
}

TEST(GlobalPlanner, ForwardOrientationFacesTheNextPose) {
  CostGrid g = freeGrid(80, 80, 0.05);
  fillRect(g, 30, 10, 50, 60, kCostLethal);
  const Pose2 start = cellPose(g, 10, 40, -2.0), goal = cellPose(g, 70, 45, 1.25);
  GlobalPlanner planner;
  std::vector<Pose2> plan;
  ASSERT_TRUE(planner.makePlan(g, start, goal, plan)) << planner.lastFailure();
  ASSERT_GT(plan.size(), 50u);
  for (std::size_t i = 0; i + 1 < plan.size(); ++i) {
    EXPECT_DOUBLE_EQ(plan[i].theta,
                     std::atan2(plan[i + 1].y - plan[i].y, plan[i + 1].x - plan[i].x))
        << "pose " << i;
    EXPECT_GE(distance(plan[i], plan[i + 1]), 0.25 * 0.05 - 1e-12);
    // Half-cell gradient steps; next to obstacles a fallback jump to a neighbour's centre, at
    // most 2 sqrt(2) cells from a point inside a cell.
    EXPECT_LE(distance(plan[i], plan[i + 1]), 0.05 * 2.0 * std::sqrt(2.0) + 1e-12);
  }
  EXPECT_DOUBLE_EQ(plan.back().theta, goal.theta);

  GlobalPlannerDef def;
  def.orientation = PlanOrientation::kNone;
  GlobalPlanner unoriented(def);
  ASSERT_TRUE(unoriented.makePlan(g, start, goal, plan));
  for (std::size_t i = 0; i + 1 < plan.size(); ++i) EXPECT_EQ(plan[i].theta, 0.0);
  EXPECT_DOUBLE_EQ(plan.back().theta, goal.theta);
}

TEST(GlobalPlanner, StraightLineInFreeSpace) {
  const CostGrid g = freeGrid(100, 40, 0.05);
  const Pose2 start = cellPose(g, 10, 20), goal = cellPose(g, 90, 20);
  GlobalPlanner planner;
  std::vector<Pose2> plan;
  ASSERT_TRUE(planner.makePlan(g, start, goal, plan));
  EXPECT_NEAR(testing::pathLength(plan), 4.0, 0.04);
  for (const Pose2& p : plan) EXPECT_NEAR(p.y, start.y, 0.03);
}

TEST(GlobalPlanner, RejectsBadDefAndBadCostmap) {
  GlobalPlannerDef def;
  def.lethal_cost = 0;
  EXPECT_THROW(GlobalPlanner{def}, Error);
  def = {};
  def.neutral_cost = 253;
  EXPECT_THROW(GlobalPlanner{def}, Error);
  def = {};
  def.default_tolerance = -1.0;
  EXPECT_THROW(GlobalPlanner{def}, Error);
  try {
    GlobalPlannerDef bad;
    bad.cost_factor = NAN;
    GlobalPlanner p(bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cost_factor"), std::string::npos);
  }
  GlobalPlanner planner;
  std::vector<Pose2> plan;
  CostGrid g = freeGrid(10, 10, 0.1);
  g.data.pop_back();
  EXPECT_THROW(planner.makePlan(g, {0.5, 0.5, 0}, {0.6, 0.6, 0}, plan), Error);
  EXPECT_THROW(planner.makePlan(freeGrid(2, 10, 0.1), {0.15, 0.5, 0}, {0.15, 0.6, 0}, plan), Error);
}

// Buffers kept between calls on maps of other sizes change nothing: bit-identical plans.
TEST(GlobalPlanner, ReusedPlannerMatchesAFreshOne) {
  std::mt19937 rng(7);
  CostGrid a = freeGrid(90, 70, 0.05), b = freeGrid(40, 50, 0.1, 3.0, -1.0);
  testing::scatterObstacles(a, rng, 12);
  testing::scatterObstacles(b, rng, 5);
  testing::inflate(a);
  testing::inflate(b);
  const auto pick = [](const CostGrid& g, int x, int y) {
    CostGrid h = g;
    fillRect(h, x - 2, y - 2, x + 3, y + 3, kCostFree);
    return h;
  };
  a = pick(pick(a, 5, 5), 80, 60);
  b = pick(pick(b, 5, 5), 33, 44);
  GlobalPlanner reused;
  std::vector<Pose2> first, again, fresh_plan;
  for (int round = 0; round < 2; ++round) {
    for (const CostGrid* g : {&a, &b}) {
      const Pose2 s = cellPose(*g, 5, 5), t = cellPose(*g, g->info.width - 7, g->info.height - 6);
      GlobalPlanner fresh;
      const bool ok_fresh = fresh.makePlan(*g, s, t, fresh_plan);
      ASSERT_EQ(reused.makePlan(*g, s, t, again), ok_fresh);
      ASSERT_EQ(again.size(), fresh_plan.size());
      for (std::size_t i = 0; i < again.size(); ++i) {
        EXPECT_EQ(again[i].x, fresh_plan[i].x);
        EXPECT_EQ(again[i].y, fresh_plan[i].y);
        EXPECT_EQ(again[i].theta, fresh_plan[i].theta);
      }
    }
  }
}

}  // namespace
}  // namespace mrpb
