#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mrpb/error.hpp"
#include "mrpb/map_io.hpp"
#include "mrpb/scenario.hpp"
#include "scratch_dir.hpp"

namespace mrpb {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// A 4 x 3 m room at 0.1 m: free inside, a wall column at x in [2.0, 2.1).
void writeRoom(const testing::ScratchDir& dir) {
  GridInfo info;
  info.width = 40;
  info.height = 30;
  info.resolution = 0.1;
  OccupancyGrid g(info, kOccupancyFree);
  for (int y = 0; y < 20; ++y) g.at(20, y) = kOccupancyOccupied;
  g.at(5, 25) = kOccupancyUnknown;
  std::filesystem::create_directories(dir.path() / "maps");
  saveMap(g, dir.path() / "maps" / "room.yaml");
}

const char* kGood = R"(name: room
family: static
description: a small test room
truth:
  map: maps/room.yaml
tests:
  - name: across
    start: [0.5, 0.5, 0]
    goal: [3.5, 0.5, 3.14]
    time_limit: 60
  - start: [0.5, 2.5, 1.57]
    goal: [3.5, 2.5, 0]
)";

std::string errorOf(const std::filesystem::path& file) {
  try {
    loadScenario(file);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

struct BadCase {
  const char* what;
  std::string from;  // text of kGood to replace
  std::string to;
  std::string field;
  int line;
};

class ScenarioValidation : public ::testing::TestWithParam<BadCase> {};

TEST_P(ScenarioValidation, ErrorNamesFileLineAndField) {
  testing::ScratchDir dir;
  writeRoom(dir);
  std::string text = kGood;
  const BadCase& c = GetParam();
  const auto at = text.find(c.from);
  ASSERT_NE(at, std::string::npos) << c.from;
  text.replace(at, c.from.size(), c.to);
  const auto file = dir.write("bad.yaml", text);
  EXPECT_THAT(errorOf(file), AllOf(HasSubstr(file.string() + ":" + std::to_string(c.line) + ":"),
                                   HasSubstr(c.field), HasSubstr("expected")))
      << c.what;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ScenarioValidation,
    ::testing::Values(
        BadCase{"family", "family: static", "family: moving", "family", 2},
        BadCase{"start shape", "start: [0.5, 2.5, 1.57]", "start: [0.5, 2.5]", "tests[1].start",
                11},
        BadCase{"number", "goal: [3.5, 0.5, 3.14]", "goal: [3.5, x, 3.14]", "tests[0].goal[1]", 9},
        BadCase{"start in the wall", "start: [0.5, 2.5, 1.57]", "start: [2.05, 1.0, 1.57]",
                "tests[1].start", 11},
        BadCase{"goal outside", "goal: [3.5, 2.5, 0]", "goal: [9.5, 2.5, 0]", "tests[1].goal", 12},
        BadCase{"missing map", "map: maps/room.yaml", "map: maps/none.yaml", "truth.map", 5},
        BadCase{"typo", "time_limit: 60", "time_limt: 60", "tests[0].time_limt", 10},
        BadCase{"negative limit", "time_limit: 60", "time_limit: -1", "tests[0].time_limit", 10},
        BadCase{"top-level typo", "description: a", "descripton: a", "descripton", 3},
        BadCase{"waypoint order",
                "tests:", "pedestrians:\n  - waypoints: [[0, 1, 1], [5, 2, 2], [4, 1, 1]]\ntests:",
                "pedestrians[0].waypoints[2]", 7},
        BadCase{"waypoint start", "tests:", "pedestrians:\n  - waypoints: [[1, 1, 1]]\ntests:",
                "pedestrians[0].waypoints[0]", 7},
        BadCase{"rectangle", "tests:", "prior:\n  unknown_rectangles: [[2, 2, 1, 3]]\ntests:",
                "prior.unknown_rectangles[0]", 7}));

TEST(ScenarioFile, LoadsMapsTestsAndDefaults) {
  testing::ScratchDir dir;
  writeRoom(dir);
  const Scenario s = loadScenario(dir.write("room.yaml", kGood));
  EXPECT_EQ(s.name, "room");
  EXPECT_EQ(s.family, ScenarioFamily::kStatic);
  ASSERT_EQ(s.tests.size(), 2u);
  EXPECT_EQ(s.tests[0].name, "across");
  EXPECT_EQ(s.tests[1].name, "test2");
  EXPECT_DOUBLE_EQ(s.tests[0].goal.theta, 3.14);
  EXPECT_EQ(s.tests[0].time_limit, 60.0);
  EXPECT_FALSE(s.tests[1].time_limit);
  EXPECT_EQ(s.truth.info.width, 40);
  // Unknown in a truth map is free floor; the prior is the truth when absent.
  EXPECT_EQ(s.truth.at(5, 25), kOccupancyFree);
  EXPECT_EQ(s.truth.at(20, 0), kOccupancyOccupied);
  EXPECT_EQ(s.prior.data, s.truth.data);
}

TEST(ScenarioFile, UnknownRectanglesAndConstantSpeedPaths) {
  testing::ScratchDir dir;
  writeRoom(dir);
  std::string text = kGood;
  text += R"(prior:
  unknown_rectangles: [[1.0, 1.0, 1.5, 2.0]]
pedestrians:
  - name: walker
    path: [[0.5, 1.5], [3.5, 1.5], [3.5, 2.5]]
    speed: 0.5
robot: {radius: 0.2}
laser: {beams: 541, range_max: 10}
time_limit: 120
)";
  const Scenario s = loadScenario(dir.write("room.yaml", text));
  // Cells whose centres are within [1.0, 1.5] x [1.0, 2.0]: columns 10..14, rows 10..19.
  int unknown = 0;
  for (std::int8_t c : s.prior.data) unknown += c == kOccupancyUnknown;
  EXPECT_EQ(unknown, 5 * 10);
  EXPECT_EQ(s.prior.at(10, 10), kOccupancyUnknown);
  EXPECT_EQ(s.prior.at(15, 10), kOccupancyFree);
  ASSERT_EQ(s.pedestrians.size(), 1u);
  const Pedestrian& p = s.pedestrians[0];
  EXPECT_EQ(p.radius, 0.25);
  EXPECT_TRUE(p.loop);
  // 3 m at 0.5 m/s, 1 m more, then back along the closing segment sqrt(10) m.
  ASSERT_EQ(p.waypoints.size(), 4u);
  EXPECT_DOUBLE_EQ(p.waypoints[1].time, 6.0);
  EXPECT_DOUBLE_EQ(p.waypoints[2].time, 8.0);
  EXPECT_NEAR(p.waypoints[3].time, 8.0 + std::sqrt(10.0) / 0.5, 1e-12);
  EXPECT_EQ(p.waypoints[3].position.x, 0.5);
  EXPECT_EQ(s.robot.radius, 0.2);
  EXPECT_FALSE(s.robot.max_vx);
  EXPECT_EQ(s.laser.beams, 541);
  EXPECT_EQ(s.laser.range_max, 10.0);
  EXPECT_EQ(s.time_limit, 120.0);
}

TEST(ScenarioFile, SaveLoadRoundTripElsewhere) {
  testing::ScratchDir dir;
  writeRoom(dir);
  std::string text = kGood;
  text +=
      "prior:\n  map: maps/room.yaml\n  unknown_rectangles: [[0.1, 0.2, 0.3, 0.4]]\n"
      "pedestrians:\n  - {name: p, radius: 0.3, loop: false, waypoints: [[0, 1, 1], "
      "[2.5, 1.1234567890123, 2]]}\nrobot: {max_vx: 0.4}\n";
  const Scenario a = loadScenario(dir.write("room.yaml", text));
  const auto copy = dir.path() / "elsewhere" / "deeper" / "copy.yaml";
  std::filesystem::create_directories(copy.parent_path());
  saveScenario(a, copy);
  const Scenario b = loadScenario(copy);
  EXPECT_EQ(b.name, a.name);
  EXPECT_EQ(b.description, a.description);
  EXPECT_EQ(b.sources.truth_map, a.sources.truth_map);
  EXPECT_EQ(b.sources.prior_map, a.sources.prior_map);
  EXPECT_EQ(b.truth.data, a.truth.data);
  EXPECT_EQ(b.prior.data, a.prior.data);
  ASSERT_EQ(b.tests.size(), a.tests.size());
  for (std::size_t i = 0; i < a.tests.size(); ++i) {
    EXPECT_EQ(b.tests[i].name, a.tests[i].name);
    EXPECT_EQ(b.tests[i].start.theta, a.tests[i].start.theta);
    EXPECT_EQ(b.tests[i].goal.x, a.tests[i].goal.x);
    EXPECT_EQ(b.tests[i].time_limit, a.tests[i].time_limit);
  }
  ASSERT_EQ(b.pedestrians.size(), 1u);
  EXPECT_FALSE(b.pedestrians[0].loop);
  EXPECT_EQ(b.pedestrians[0].radius, 0.3);
  EXPECT_EQ(b.pedestrians[0].waypoints[1].position.x, 1.1234567890123);  // bit-exact
  EXPECT_EQ(b.robot.max_vx, 0.4);
  // Paths are written relative to the new file.
  std::ifstream in(copy);
  const std::string saved((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(saved, HasSubstr("map: ../../maps/room.yaml"));
}

// A world-only truth: one 1 x 0.2 m wall (model at x=1, link 0.5 m further along the rotated
// model frame), a table leg cylinder, and a box above the laser plane.
TEST(ScenarioFile, TruthFromGazeboWorldShapes) {
  testing::ScratchDir dir;
  dir.write("w.world", R"(<sdf version='1.6'><world name='default'>
  <model name='m'><pose>1 0 0 0 0 1.5707963267948966</pose>
    <link name='l'><pose>0.5 0 0 0 0 0</pose>
      <collision name='c'><pose>0 0 0.5 0 0 0</pose><geometry><box><size>1 0.2 1</size></box></geometry></collision>
      <collision name='top'><pose>0 0 2 0 0 0</pose><geometry><box><size>3 3 0.1</size></box></geometry></collision>
    </link></model>
  <model name='leg'><pose>-1 -1 0 0 0 0</pose><link name='l'>
      <collision name='c'><pose>0 0 0.4 0 0 0</pose><geometry><cylinder><radius>0.1</radius><length>0.8</length></cylinder></geometry></collision>
  </link></model>
</world></sdf>)");
  const auto file = dir.write("w.yaml", R"(name: w
family: static
truth: {world: w.world, world_resolution: 0.05}
tests:
  - {start: [0, 0, 0], goal: [2, 0, 0]}
)");
  const Scenario s = loadScenario(file);
  const GridInfo& g = s.truth.info;
  auto occupied = [&](double x, double y) {
    return s.truth.at(g.worldToMapX(x), g.worldToMapY(y)) == kOccupancyOccupied;
  };
  // The wall: centre (1, 0.5), 1 m along y, 0.2 m along x.
  EXPECT_TRUE(occupied(1.0, 0.5));
  EXPECT_TRUE(occupied(1.05, 0.9));
  EXPECT_FALSE(occupied(1.0, 1.2));
  EXPECT_FALSE(occupied(1.3, 0.5));
  EXPECT_TRUE(occupied(-1.0, -1.0));
  EXPECT_FALSE(occupied(-1.0, -1.2));
  // The top plate (above the 0.2 m laser plane) is not there: (2, 0) is free.
  EXPECT_FALSE(occupied(2.0, 0.0));
  // Bounds: the shapes +1 m.
  EXPECT_NEAR(g.origin_x, -2.1, 0.051);
  EXPECT_NEAR(g.origin_y, -2.1, 0.051);
  EXPECT_NEAR(g.origin_x + g.sizeX(), 2.1, 0.051);
}

TEST(ResolveScenarios, BuiltinNameFileAndDir) {
  testing::ScratchDir dir;
  writeRoom(dir);
  const auto suite = dir.path();
  const auto room = dir.write("room.yaml", kGood);
  dir.write("other.yaml", kGood);
  // A ROS map.yaml beside the scenarios is not a scenario.
  saveMap(loadMap(suite / "maps" / "room.yaml"), suite / "plain_map.yaml");
  const auto all = resolveScenarios("builtin", suite);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].filename(), "other.yaml");
  EXPECT_EQ(all[1].filename(), "room.yaml");
  EXPECT_EQ(resolveScenarios("room", suite), std::vector<std::filesystem::path>{room});
  EXPECT_EQ(resolveScenarios(room.string(), "/nonexistent"),
            std::vector<std::filesystem::path>{room});
  EXPECT_EQ(resolveScenarios(suite.string(), "/nonexistent").size(), 2u);
  EXPECT_THROW(resolveScenarios("nothing_like_this", suite), Error);
}

}  // namespace
}  // namespace mrpb
