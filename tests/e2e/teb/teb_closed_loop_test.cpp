// End to end: teb_nlopt and teb_ipopt through the real plugin on every test of the MRPB static
// and partially unknown scenarios (imported into a scratch folder with mrpb::importMrpb).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mrpb/episode.hpp"
#include "mrpb/episode_setup.hpp"
#include "mrpb/plugin_loader.hpp"
#include "mrpb/scenario.hpp"
#include "mrpb/scenario_import.hpp"
#include "mrpb_test_data.hpp"

namespace {

struct Case {
  const char* planner;
  const char* scenario;
  int test;  // 1-based, as in config.txt
};

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  return std::string(info.param.planner) + "_" + info.param.scenario + "_" +
         std::to_string(info.param.test);
}

class TebOnMrpb : public ::testing::TestWithParam<Case> {
 protected:
  // One import per process: CTest runs each test in its own process, in parallel.
  static const mrpb::Scenario& scenario(const std::filesystem::path& data,
                                        const std::string& name) {
    static std::map<std::string, mrpb::Scenario> loaded;
    auto it = loaded.find(name);
    if (it != loaded.end()) return it->second;
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("mrpb-teb-e2e-" + std::to_string(getpid()));
    std::filesystem::remove_all(dir);
    mrpb::importMrpb(data, dir);
    mrpb::Scenario s = mrpb::loadScenario(dir / (name + ".yaml"));
    std::filesystem::remove_all(dir);
    return loaded.emplace(name, std::move(s)).first->second;
  }
};

TEST_P(TebOnMrpb, ReachesTheGoalWithoutCollisionInPlausibleTime) {
  MRPB_REQUIRE_DATA(data);
  const Case& c = GetParam();
  const mrpb::Scenario& s = scenario(data, c.scenario);
  ASSERT_LE(c.test, static_cast<int>(s.tests.size()));
  const mrpb::EpisodeDef def = mrpb::episodeFromScenario(s, c.test - 1);

  mrpb::PluginRegistry registry;
  registry.loadDirectories({MRPB_PLUGIN_BUILD_DIR});
  mrpb::PlannerInstance planner(registry.get(c.planner), mrpb::toPluginRobot(def));
  const mrpb::EpisodeResult r = mrpb::runEpisode(def, planner);

  ASSERT_EQ(r.outcome, mrpb::Outcome::kSuccess) << r.detail;
  EXPECT_TRUE(r.collisions.empty());
  EXPECT_GT(r.metrics.d_o, 0.0);
  // Plausible: no faster than the shortest path at full speed, no slower than 3x that + turns.
  const double fastest = r.shortest_path_length / def.robot.v_max;
  EXPECT_GT(r.metrics.T, fastest);
  EXPECT_LT(r.metrics.T, 3.0 * fastest + 30.0);
  RecordProperty("T", std::to_string(r.metrics.T));
  RecordProperty("d_o", std::to_string(r.metrics.d_o));
}

struct ScenarioTests {
  const char* name;
  int count;  // tests in config.txt
};

std::vector<Case> everyTest(const char* planner, const std::vector<ScenarioTests>& scenarios) {
  std::vector<Case> cases;
  for (const ScenarioTests& s : scenarios) {
    for (int t = 1; t <= s.count; ++t) cases.push_back({planner, s.name, t});
  }
  return cases;
}

const std::vector<ScenarioTests> kStatic = {
    {"office02", 3},    {"shopping_mall", 3}, {"maze", 3}, {"room02", 3},
    {"office01add", 3}, {"narrow_graph", 3},  {"track", 1}};

const std::vector<ScenarioTests> kPartiallyUnknown = {{"office02_partially_unknown", 3},
                                                      {"shopping_mall_partially_unknown", 3}};

// Every static test with both planners (~1 s CPU per episode each).
INSTANTIATE_TEST_SUITE_P(NloptStatic, TebOnMrpb,
                         ::testing::ValuesIn(everyTest("teb_nlopt", kStatic)), caseName);
INSTANTIATE_TEST_SUITE_P(IpoptStatic, TebOnMrpb,
                         ::testing::ValuesIn(everyTest("teb_ipopt", kStatic)), caseName);

// Partially unknown: they pass since the global costmap keeps walls it learns in unknown space,
// a route that grows does not cost progress, and a band that a wall seen late cuts beyond the
// checked poses is reset (teb_nlopt's office02 test 2; docs/planners/teb.md).
INSTANTIATE_TEST_SUITE_P(NloptPartiallyUnknown, TebOnMrpb,
                         ::testing::ValuesIn(everyTest("teb_nlopt", kPartiallyUnknown)), caseName);
INSTANTIATE_TEST_SUITE_P(IpoptPartiallyUnknown, TebOnMrpb,
                         ::testing::ValuesIn(everyTest("teb_ipopt", kPartiallyUnknown)), caseName);

}  // namespace
