#include <gtest/gtest.h>
#include <unistd.h>

#include "mrpb/scenario.hpp"
#include "mrpb/scenario_import.hpp"
#include "mrpb_test_data.hpp"
#include "scratch_dir.hpp"

namespace mrpb {
namespace {

class MrpbImport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto data = testing::mrpbDataDir();
    if (!data) return;
    // One folder per process: CTest runs each test of this suite in its own process, in parallel.
    out_ =
        std::filesystem::temp_directory_path() / ("mrpb_import_test-" + std::to_string(getpid()));
    std::filesystem::remove_all(out_);
    result_ = importMrpb(*data, out_);
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(out_); }
  static Scenario load(const std::string& name) { return loadScenario(out_ / (name + ".yaml")); }

  static inline std::filesystem::path out_;
  static inline MrpbImportResult result_;
};

TEST_F(MrpbImport, WritesAllTwelveScenariosWithTheirTests) {
  MRPB_REQUIRE_DATA(data);
  ASSERT_EQ(result_.scenario_files.size(), 12u);
  const std::pair<const char*, std::size_t> expected[] = {{"office02", 3},
                                                          {"shopping_mall", 3},
                                                          {"maze", 3},
                                                          {"room02", 3},
                                                          {"office01add", 3},
                                                          {"narrow_graph", 3},
                                                          {"track", 1},
                                                          {"office02_partially_unknown", 3},
                                                          {"shopping_mall_partially_unknown", 3},
                                                          {"office02_dynamic", 3},
                                                          {"shopping_mall_dynamic", 3},
                                                          {"six_people", 1}};
  for (const auto& [name, tests] : expected) {
    const Scenario s = load(name);  // also checks every start and goal is free in the truth
    EXPECT_EQ(s.tests.size(), tests) << name;
    EXPECT_EQ(s.truth.info.resolution, 0.05) << name;
    for (std::int8_t c : s.truth.data) ASSERT_NE(c, kOccupancyUnknown) << name;
  }
}

TEST_F(MrpbImport, ReadsConfigPosesExactly) {
  MRPB_REQUIRE_DATA(data);
  const Scenario maze = load("maze");
  EXPECT_EQ(maze.family, ScenarioFamily::kStatic);
  EXPECT_EQ(maze.tests[0].start.x, 8.671);
  EXPECT_EQ(maze.tests[0].start.y, -12.264);
  EXPECT_EQ(maze.tests[0].start.theta, 1.571);
  EXPECT_EQ(maze.tests[2].goal.x, 0.561);
  EXPECT_EQ(maze.tests[2].goal.theta, 0.0);
  EXPECT_EQ(maze.prior.info.resolution, 0.1);
  EXPECT_EQ(maze.prior.info.origin_x, -19.0);
}

TEST_F(MrpbImport, PartiallyUnknownUsesTheCompleteTruthAndTheBlurredPrior) {
  MRPB_REQUIRE_DATA(data);
  const Scenario s = load("office02_partially_unknown");
  EXPECT_EQ(s.family, ScenarioFamily::kPartiallyUnknown);
  EXPECT_TRUE(std::filesystem::equivalent(s.sources.truth_map, data / "maps/office02/map.yaml"));
  EXPECT_TRUE(std::filesystem::equivalent(s.sources.prior_map,
                                          data / "map10cm/office02_partially_unknown/map.yaml"));
  EXPECT_EQ(s.truth.data, load("office02").truth.data);
  // The blurred rectangle is unknown in the prior at the map centre.
  const GridInfo& g = s.prior.info;
  EXPECT_EQ(s.prior.at(g.worldToMapX(0.0), g.worldToMapY(0.0)), kOccupancyUnknown);
}

TEST_F(MrpbImport, DynamicScenariosHaveTheWorldsPeople) {
  MRPB_REQUIRE_DATA(data);
  const Scenario office = load("office02_dynamic");
  ASSERT_EQ(office.pedestrians.size(), 2u);
  // office02_dynamic.world, actor1's trajectory, read by hand: (t, x, y).
  const double office_wp[][3] = {{0, 0, 8},  {20, 0, 4}, {25, 1, 4}, {45, 7, 4},
                                 {50, 6, 4}, {65, 0, 4}, {70, 0, 5}, {80, 0, 8}};
  for (const auto& [wt, wx, wy] : office_wp) {
    const Vec2 p = office.pedestrians[0].positionAt(wt);
    EXPECT_NEAR(p.x, wx, 1e-12) << "t = " << wt;
    EXPECT_NEAR(p.y, wy, 1e-12) << "t = " << wt;
  }
  EXPECT_NEAR(office.pedestrians[0].positionAt(35.0).x, 4.0, 1e-12);  // (1,4) -> (7,4)
  EXPECT_NEAR(office.pedestrians[1].positionAt(0.0).x, -1.0, 1e-12);
  EXPECT_NEAR(office.pedestrians[1].positionAt(20.0).x, 4.0, 1e-12);
  EXPECT_EQ(load("shopping_mall_dynamic").pedestrians.size(), 2u);
  const Scenario six = load("six_people");
  EXPECT_EQ(six.family, ScenarioFamily::kDynamic);
  ASSERT_EQ(six.pedestrians.size(), 6u);
  // six_people.world, actor1: (1,5) at 0 s, (1,0) at 20 s, (1,0) at 25 s, (1,5) at 45 and 50 s.
  const Pedestrian& a1 = six.pedestrians[0];
  EXPECT_EQ(a1.name, "actor1");
  EXPECT_EQ(a1.radius, 0.25);
  EXPECT_TRUE(a1.loop);
  ASSERT_EQ(a1.waypoints.size(), 5u);
  const double t[] = {0, 20, 25, 45, 50};
  const double y[] = {5, 0, 0, 5, 5};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(a1.waypoints[i].time, t[i]);
    EXPECT_EQ(a1.waypoints[i].position.x, 1.0);
    EXPECT_EQ(a1.waypoints[i].position.y, y[i]);
  }
  // positionAt meets every waypoint at its time, and starts over after the last one.
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(a1.positionAt(t[i]).x, 1.0) << t[i];
    EXPECT_NEAR(a1.positionAt(t[i]).y, y[i], 1e-12) << t[i];
    EXPECT_NEAR(a1.positionAt(50.0 + t[i]).y, y[i], 1e-12) << 50.0 + t[i];
  }
  EXPECT_NEAR(a1.positionAt(10.0).y, 2.5, 1e-12);  // halfway from (1,5) to (1,0)
  // actor5's second pose has 7 numbers in the world file; x and y are still (1, -1).
  EXPECT_EQ(six.pedestrians[4].waypoints[1].time, 30.0);
  EXPECT_EQ(six.pedestrians[4].waypoints[1].position.x, 1.0);
  EXPECT_EQ(six.pedestrians[4].waypoints[1].position.y, -1.0);
  // The open space covers x -4..4, y -5..10 with margin, all free.
  const GridInfo& g = six.truth.info;
  EXPECT_LE(g.origin_x, -5.0);
  EXPECT_LE(g.origin_y, -6.0);
  EXPECT_GE(g.origin_x + g.sizeX(), 5.0);
  EXPECT_GE(g.origin_y + g.sizeY(), 11.0);
  for (std::int8_t c : six.truth.data) ASSERT_EQ(c, kOccupancyFree);
}

TEST_F(MrpbImport, ReferencesMrpbMapsWithoutCopyingThem) {
  MRPB_REQUIRE_DATA(data);
  std::size_t files = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(out_)) {
    files += e.is_regular_file();
    EXPECT_NE(e.path().extension(), ".world");
  }
  EXPECT_EQ(files, 12u + 2u);  // 12 scenarios + six_people's generated map (.yaml, .pgm)
  EXPECT_NE(load("office02").sources.truth_map.string().find("maps/office02/map.yaml"),
            std::string::npos);
}

TEST_F(MrpbImport, LogReportsWorldShapesAndMeshes) {
  MRPB_REQUIRE_DATA(data);
  std::string log;
  for (const std::string& line : result_.log) log += line + "\n";
  EXPECT_NE(log.find("office01add.world: 69 boxes and 16 cylinders"), std::string::npos) << log;
  EXPECT_NE(log.find("mesh not used as geometry: table_marble"), std::string::npos);
  // Track's 0.15 m walls, whose inside and far side the 5 cm map has as unknown, agree fully
  // once unknown cells count (with the pose chain wrong, 62 % would).
  EXPECT_NE(log.find("track.world: 87 boxes and 0 cylinders cut at 0.2 m, 0 shapes above/below "
                     "that plane, 0 actors; 100% of their cells agree"),
            std::string::npos)
      << log;
}

}  // namespace
}  // namespace mrpb
