// Property checks on random obstacle fields and on a real MRPB map, against brute force.
#include <gtest/gtest.h>

#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "mrpb/global_planner.hpp"
#include "mrpb/map_io.hpp"
#include "mrpb_test_data.hpp"
#include "planner_test_grids.hpp"

namespace mrpb {
namespace {

using testing::cellPose;
using testing::costAt;

// What the planner may enter with the default lethal_cost 253: costmap values up to 251.
bool plannerPassable(std::uint8_t c) { return c < 252; }

struct Variant {
  std::string name;
  GlobalPlannerDef def;
};

std::vector<Variant> variants() {
  GlobalPlannerDef astar, grid, linear;
  astar.use_dijkstra = false;
  grid.use_grid_path = true;
  linear.use_quadratic = false;
  return {{"Default", {}}, {"AStar", astar}, {"GridPath", grid}, {"Linear", linear}};
}

void PrintTo(const Variant& v, std::ostream* os) { *os << v.name; }

class RandomFields : public ::testing::TestWithParam<Variant> {};

// On inflated random fields: a plan exists exactly when the cells are 4-connected through
// passable cells, and no pose ever lies in an inscribed or lethal cell.
TEST_P(RandomFields, PlansExactlyWhenConnectedAndNeverEntersInscribedCells) {
  GlobalPlanner planner(GetParam().def);
  std::vector<Pose2> plan;
  int planned = 0;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    std::mt19937 rng(seed);
    CostGrid g = testing::freeGrid(90, 80, 0.05, -2.0, 1.0);
    testing::scatterObstacles(g, rng, 18);
    testing::inflate(g);
    std::uniform_int_distribution<int> ux(1, 88), uy(1, 78);
    int sx, sy, gx, gy;
    do {
      sx = ux(rng), sy = uy(rng);
    } while (g.at(sx, sy) != kCostFree);
    do {
      gx = ux(rng), gy = uy(rng);
    } while (g.at(gx, gy) != kCostFree);
    std::uniform_real_distribution<double> jitter(-0.024, 0.024);
    const Pose2 start{g.info.mapToWorldX(sx) + jitter(rng), g.info.mapToWorldY(sy) + jitter(rng),
                      0};
    const Pose2 goal{g.info.mapToWorldX(gx) + jitter(rng), g.info.mapToWorldY(gy) + jitter(rng), 1};
    CostGrid ringed = g;
    testing::outline(ringed);
    const bool connected = testing::connected4(ringed, sx, sy, gx, gy, plannerPassable);
    const bool ok = planner.makePlan(g, start, goal, plan);
    ASSERT_EQ(ok, connected) << "seed " << seed << ": " << planner.lastFailure();
    if (!ok) continue;
    ++planned;
    for (std::size_t i = 0; i < plan.size(); ++i) {
      ASSERT_LT(costAt(g, plan[i]), kCostInscribed) << "seed " << seed << " pose " << i;
    }
    EXPECT_EQ(plan.front().x, start.x);
    EXPECT_EQ(plan.back().y, goal.y);
  }
  EXPECT_GE(planned, 15);
}

INSTANTIATE_TEST_SUITE_P(GlobalPlanner, RandomFields, ::testing::ValuesIn(variants()),
                         [](const auto& p) { return p.param.name; });

// Binary maps (free or lethal): the gradient path is a near-Euclidean geodesic, so its length
// lies between the Euclidean-optimal one (at most 8 % below the 8-connected grid path) and a
// few % above the 8-connected grid path.
void expectNearShortest(const CostGrid& g, const Pose2& start, const Pose2& goal,
                        const GlobalPlannerDef& def, const std::string& what) {
  GlobalPlanner planner(def);
  std::vector<Pose2> plan;
  const int sx = g.info.worldToMapX(start.x), sy = g.info.worldToMapY(start.y);
  const int gx = g.info.worldToMapX(goal.x), gy = g.info.worldToMapY(goal.y);
  const auto shortest = testing::shortestGridPath(g, sx, sy, gx, gy, plannerPassable);
  const bool ok = planner.makePlan(g, start, goal, plan);
  ASSERT_EQ(ok, shortest.has_value()) << what << ": " << planner.lastFailure();
  if (!ok) return;
  const double length = testing::pathLength(plan);
  EXPECT_LE(length, *shortest * 1.03 + 2 * g.info.resolution) << what;
  EXPECT_GE(length, *shortest * 0.92 - 2 * g.info.resolution) << what;
}

TEST(GlobalPlannerLength, NearTheShortestGridPathOnRandomMaps) {
  for (unsigned seed = 100; seed < 120; ++seed) {
    std::mt19937 rng(seed);
    CostGrid g = testing::freeGrid(120, 100, 0.05);
    testing::scatterObstacles(g, rng, 25);
    testing::outline(g);
    testing::fillRect(g, 2, 2, 8, 8, kCostFree);
    testing::fillRect(g, 110, 90, 118, 98, kCostFree);
    expectNearShortest(g, cellPose(g, 4, 4), cellPose(g, 114, 94), {},
                       "seed " + std::to_string(seed));
  }
}

// office02 costs as the global costmap would make them: occupied lethal, unknown 255, inflated.
CostGrid officeCosts(const std::filesystem::path& dir, bool inflated) {
  const OccupancyGrid map = loadMap(dir / "maps/office02/map.yaml");
  CostGrid g(map.info, kCostFree);
  for (std::size_t i = 0; i < map.data.size(); ++i) {
    if (map.data[i] == kOccupancyUnknown) g.data[i] = kCostUnknown;
    if (map.data[i] >= kOccupancyOccupied) g.data[i] = kCostLethal;
  }
  testing::InflationSpec spec;
  if (!inflated) spec.inflation_radius = spec.inscribed_radius;
  testing::inflate(g, spec);
  return g;
}

// office02's three start/goal pairs (map10cm/office02/config.txt).
const std::vector<std::pair<Pose2, Pose2>> kOfficeTests = {
    {{-12.547, 8.542, 0.0}, {13.059, 1.702, 0.0}},
    {{13.318, -9.619, 1.571}, {-12.364, -8.959, 3.142}},
    {{-12.625, -0.305, 0.0}, {6.275, 8.438, 3.142}},
};

TEST(GlobalPlannerOffice02, PlansEveryTestSafely) {
  MRPB_REQUIRE_DATA(data);
  const CostGrid g = officeCosts(data, true);
  GlobalPlanner planner;
  std::vector<Pose2> plan;
  for (const auto& [start, goal] : kOfficeTests) {
    ASSERT_TRUE(planner.makePlan(g, start, goal, plan)) << planner.lastFailure();
    for (std::size_t i = 0; i < plan.size(); ++i) {
      ASSERT_LT(costAt(g, plan[i]), kCostInscribed) << "pose " << i;
      ASSERT_NE(costAt(g, plan[i]), kCostUnknown) << "pose " << i;
    }
    EXPECT_GT(testing::pathLength(plan), distance(start, goal));
  }
}

TEST(GlobalPlannerOffice02, NearTheShortestGridPath) {
  MRPB_REQUIRE_DATA(data);
  const CostGrid g = officeCosts(data, false);
  GlobalPlannerDef def;
  def.allow_unknown = false;
  for (const auto& [start, goal] : kOfficeTests) {
    expectNearShortest(g, start, goal, def, "office02");
  }
}

}  // namespace
}  // namespace mrpb
