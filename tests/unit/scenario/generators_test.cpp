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
  for (const Pedestrian& p : dynamic.scenario.pedestrians) {
    ASSERT_EQ(p.waypoints.size(), 3u);  // there and back
    const double len = std::hypot(p.waypoints[1].position.x - p.waypoints[0].position.x,
                                  p.waypoints[1].position.y - p.waypoints[0].position.y);
    const double speed = len / p.waypoints[1].time;
    EXPECT_GE(speed, 0.29);
    EXPECT_LE(speed, 0.41);
  }
  def.people = 0;
  def.unknown = {{-6.5, -3.85, 6.5, 3.85}};
  EXPECT_EQ(generateScenario("office", def).scenario.family, ScenarioFamily::kPartiallyUnknown);
  EXPECT_THROW(generateScenario("volcano", def), Error);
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
