#include <cmath>
#include <deque>

#include <gtest/gtest.h>

#include "mrpb/error.hpp"
#include "mrpb/scenario.hpp"
#include "mrpb/scenario_generators.hpp"
#include "scratch_dir.hpp"

namespace mrpb {
namespace {

// Brute force, independent of the generators' own code: a cell is passable when no occupied
// cell centre lies within `radius` of its centre; 4-connected BFS over passable cells.
bool connected(const OccupancyGrid& map, double radius, const Pose2& a, const Pose2& b) {
  const GridInfo& g = map.info;
  const int r = static_cast<int>(std::ceil(radius / g.resolution));
  auto passable = [&](int x, int y) {
    if (!g.contains(x, y)) return false;
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        if (std::hypot(dx, dy) * g.resolution > radius) continue;
        if (!g.contains(x + dx, y + dy) || map.at(x + dx, y + dy) != kOccupancyFree) return false;
      }
    }
    return true;
  };
  const int sx = g.worldToMapX(a.x), sy = g.worldToMapY(a.y);
  const int gx = g.worldToMapX(b.x), gy = g.worldToMapY(b.y);
  if (!passable(sx, sy) || !passable(gx, gy)) return false;
  std::vector<char> seen(g.size(), 0);
  std::deque<std::pair<int, int>> queue{{sx, sy}};
  seen[g.index(sx, sy)] = 1;
  while (!queue.empty()) {
    const auto [x, y] = queue.front();
    queue.pop_front();
    if (x == gx && y == gy) return true;
    for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int nx = x + dx, ny = y + dy;
      if (g.contains(nx, ny) && !seen[g.index(nx, ny)] && passable(nx, ny)) {
        seen[g.index(nx, ny)] = 1;
        queue.emplace_back(nx, ny);
      }
    }
  }
  return false;
}

// MRPB's actors: out along one leg and back at a walking speed, standing 5-10 s at each end.
void expectPacing(const Pedestrian& p, double min_speed, double max_speed, double min_leg,
                  double max_leg) {
  ASSERT_EQ(p.waypoints.size(), 5u) << p.name;
  const auto& w = p.waypoints;
  const double leg =
      std::hypot(w[1].position.x - w[0].position.x, w[1].position.y - w[0].position.y);
  EXPECT_GE(leg, min_leg - 0.15) << p.name;
  EXPECT_LE(leg, max_leg + 0.15) << p.name;
  const double speed = leg / w[1].time;
  EXPECT_GE(speed, min_speed - 0.01) << p.name;
  EXPECT_LE(speed, max_speed + 0.01) << p.name;
  EXPECT_EQ(w[1].position.x, w[2].position.x);  // standing
  EXPECT_EQ(w[1].position.y, w[2].position.y);
  EXPECT_GE(w[2].time - w[1].time, 5.0 - 1e-9);
  EXPECT_LE(w[2].time - w[1].time, 10.0 + 1e-9);
  EXPECT_NEAR(w[3].time - w[2].time, w[1].time, 1e-9);  // back at the same speed
  EXPECT_EQ(w[3].position.x, w[0].position.x);
  EXPECT_NEAR(w[4].time - w[3].time, w[2].time - w[1].time, 1e-9);
}

GenerateDef defFor(std::uint64_t seed) {
  GenerateDef def;
  def.seed = seed;
  def.resolution = 0.1;
  return def;
}

class Generator : public ::testing::TestWithParam<std::string> {};

TEST_P(Generator, DeterministicPerSeed) {
  const GeneratedScenario a = generateScenario(GetParam(), defFor(42));
  const GeneratedScenario b = generateScenario(GetParam(), defFor(42));
  const GeneratedScenario c = generateScenario(GetParam(), defFor(43));
  EXPECT_EQ(a.map.data, b.map.data);
  ASSERT_EQ(a.scenario.tests.size(), b.scenario.tests.size());
  for (std::size_t i = 0; i < a.scenario.tests.size(); ++i) {
    EXPECT_EQ(a.scenario.tests[i].start.x, b.scenario.tests[i].start.x);
    EXPECT_EQ(a.scenario.tests[i].goal.y, b.scenario.tests[i].goal.y);
  }
  ASSERT_EQ(a.scenario.pedestrians.size(), b.scenario.pedestrians.size());
  for (std::size_t i = 0; i < a.scenario.pedestrians.size(); ++i) {
    EXPECT_EQ(a.scenario.pedestrians[i].waypoints.back().time,
              b.scenario.pedestrians[i].waypoints.back().time);
  }
  // Another seed, another scenario (crowd's map is open floor: its people differ instead).
  const bool same_map = a.map.data == c.map.data;
  const bool same_people =
      !a.scenario.pedestrians.empty() && a.scenario.pedestrians[0].waypoints[1].position.x ==
                                             c.scenario.pedestrians[0].waypoints[1].position.x;
  EXPECT_FALSE(same_map && (a.scenario.pedestrians.empty() || same_people));
}

TEST_P(Generator, TestsAreConnectedForTheRobot) {
  for (std::uint64_t seed : {1, 2}) {
    GenerateDef def = defFor(seed);
    def.tests = 4;
    const GeneratedScenario g = generateScenario(GetParam(), def);
    ASSERT_EQ(g.scenario.tests.size(), 4u);
    for (const ScenarioTest& t : g.scenario.tests) {
      EXPECT_TRUE(connected(g.map, def.robot_radius, t.start, t.goal))
          << GetParam() << " seed " << seed << " " << t.name << " (" << t.start.x << ", "
          << t.start.y << ") -> (" << t.goal.x << ", " << t.goal.y << ")";
      EXPECT_GT(distance(t.start, t.goal), 2.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Kinds, Generator,
                         ::testing::Values("maze", "office", "mall", "house", "uturn", "acute",
                                           "crowd"));

TEST(Generators, MazeCorridorsAreAtLeastOneMetreWide) {
  const GeneratedScenario g = generateScenario("maze", defFor(9));
  // Every free cell of a 1 m corridor has free cells across: no free run between walls along x
  // or y is shorter than 1 m unless it is a dead-end wall stub (none in a backtracker maze).
  const GridInfo& info = g.map.info;
  for (int y = 0; y < info.height; ++y) {
    int run = 0;
    for (int x = 0; x < info.width; ++x) {
      if (g.map.at(x, y) == kOccupancyFree) {
        ++run;
      } else {
        EXPECT_TRUE(run == 0 || run * info.resolution >= 1.0 - 1e-9)
            << "row " << y << " run " << run;
        run = 0;
      }
    }
  }
}

TEST(Generators, PeopleAndUnknownAreasSetTheFamily) {
  GenerateDef def = defFor(5);
  def.people = 2;
  const GeneratedScenario dynamic = generateScenario("office", def);
  EXPECT_EQ(dynamic.scenario.family, ScenarioFamily::kDynamic);
  ASSERT_EQ(dynamic.scenario.pedestrians.size(), 2u);
  for (const Pedestrian& p : dynamic.scenario.pedestrians) expectPacing(p, 0.2, 0.4, 5.0, 8.0);
  def.people = 0;
  def.unknown = {{-6.5, -3.85, 6.5, 3.85}};
  EXPECT_EQ(generateScenario("office", def).scenario.family, ScenarioFamily::kPartiallyUnknown);
  EXPECT_THROW(generateScenario("volcano", def), Error);
}

TEST(Generators, CrowdPacesLikeSixPeople) {
  const GeneratedScenario g = generateScenario("crowd", defFor(6));
  ASSERT_EQ(g.scenario.pedestrians.size(), 6u);
  for (const Pedestrian& p : g.scenario.pedestrians) {
    expectPacing(p, 0.15, 0.28, 4.0, 6.0);
    for (const PedestrianWaypoint& w : p.waypoints) {
      EXPECT_LE(std::abs(w.position.x), 4.0 + 1e-9);
      EXPECT_GE(w.position.y, -1.0 - 1e-9);
      EXPECT_LE(w.position.y, 8.0 + 1e-9);
    }
  }
}

// Shortest 8-connected route of a disc of `radius` (brute force, as `connected`), with the
// cells inside `free_rects` taken as free.
double routeLength(const OccupancyGrid& map, double radius, const std::vector<Rect>& free_rects,
                   const Pose2& a, const Pose2& b) {
  const GridInfo& g = map.info;
  const int r = static_cast<int>(std::ceil(radius / g.resolution));
  auto freeCell = [&](int x, int y) {
    if (!g.contains(x, y)) return false;
    const double wx = g.mapToWorldX(x), wy = g.mapToWorldY(y);
    for (const Rect& f : free_rects) {
      if (wx >= f.x0 && wx <= f.x1 && wy >= f.y0 && wy <= f.y1) return true;
    }
    return map.at(x, y) == kOccupancyFree;
  };
  std::vector<char> passable(g.size(), 0);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      bool ok = true;
      for (int dy = -r; dy <= r && ok; ++dy) {
        for (int dx = -r; dx <= r && ok; ++dx) {
          if (std::hypot(dx, dy) * g.resolution <= radius && !freeCell(x + dx, y + dy)) ok = false;
        }
      }
      passable[g.index(x, y)] = ok;
    }
  }
  // Bellman-Ford style relaxation until nothing changes: slow, but independent of Dijkstra.
  std::vector<double> d(g.size(), 1e18);
  d[g.index(g.worldToMapX(a.x), g.worldToMapY(a.y))] = 0.0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int y = 0; y < g.height; ++y) {
      for (int x = 0; x < g.width; ++x) {
        if (!passable[g.index(x, y)]) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            if (!g.contains(x + dx, y + dy) || !passable[g.index(x + dx, y + dy)]) continue;
            const double via = d[g.index(x + dx, y + dy)] + std::hypot(dx, dy) * g.resolution;
            if (via < d[g.index(x, y)] - 1e-12) d[g.index(x, y)] = via, changed = true;
          }
        }
      }
    }
  }
  return d[g.index(g.worldToMapX(b.x), g.worldToMapY(b.y))];
}

TEST(Generators, HiddenWallsLengthenTheRouteWhenAsked) {
  GenerateDef def = defFor(7);
  def.width = 16.0;
  def.height = 12.0;
  def.unknown = {{-4.0, -3.0, 4.0, 3.0}};
  def.min_detour = 1.4;
  const GeneratedScenario g = generateScenario("office", def);
  const double radius = def.robot_radius + 0.1;
  for (const ScenarioTest& t : g.scenario.tests) {
    const double first_plan = routeLength(g.map, radius, def.unknown, t.start, t.goal);
    const double truth = routeLength(g.map, radius, {}, t.start, t.goal);
    EXPECT_LT(first_plan, 1e17) << t.name;
    EXPECT_GE(truth, 1.4 * first_plan - 0.3) << t.name;  // cell rounding of the poses
  }
}

TEST(Generators, WrittenScenarioLoadsBackWithItsUnknownArea) {
  testing::ScratchDir dir;
  GenerateDef def = defFor(3);
  def.unknown = {{-2.0, -2.0, 2.0, 2.0}};
  GeneratedScenario g = generateScenario("office", def);
  writeGeneratedScenario(g, dir.path() / "o.yaml", dir.path() / "maps" / "o.yaml");
  const Scenario s = loadScenario(dir.path() / "o.yaml");
  EXPECT_EQ(s.truth.data, g.map.data);
  const GridInfo& p = s.prior.info;
  EXPECT_EQ(s.prior.at(p.worldToMapX(0.0), p.worldToMapY(0.0)), kOccupancyUnknown);
  EXPECT_NE(s.prior.at(p.worldToMapX(5.0), p.worldToMapY(0.0)), kOccupancyUnknown);
}

TEST(BuiltinSuite, EveryScenarioLoadsAndEachFamilyIsCovered) {
  const auto files = resolveScenarios("builtin", MRPB_TEST_BUILTIN_SCENARIOS);
  ASSERT_EQ(files.size(), 12u);
  int families[3] = {0, 0, 0};
  for (const auto& f : files) {
    const Scenario s = loadScenario(f);
    EXPECT_GE(s.tests.size(), 3u) << f;
    ++families[static_cast<int>(s.family)];
    for (const ScenarioTest& t : s.tests) {
      EXPECT_TRUE(connected(s.truth, 0.17, t.start, t.goal)) << f << " " << t.name;
    }
  }
  EXPECT_EQ(families[0], 7);
  EXPECT_EQ(families[1], 2);
  EXPECT_EQ(families[2], 3);
}

}  // namespace
}  // namespace mrpb
