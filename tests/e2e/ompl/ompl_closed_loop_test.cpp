// End to end: the OMPL plugin's planners (ompl_geometric, ompl_control, teb_ompl) in closed loop
// through the plugin loader and the episode runner, on imported MRPB static tests and on a scene
// whose global plan runs into an obstacle the prior map does not show.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "mrpb/episode.hpp"
#include "mrpb/episode_setup.hpp"
#include "mrpb/plugin_loader.hpp"
#include "mrpb/scenario.hpp"
#include "mrpb/scenario_import.hpp"
#include "mrpb_test_data.hpp"

namespace {

const std::filesystem::path kPlugins = MRPB_PLUGIN_BUILD_DIR;

mrpb::EpisodeResult run(const mrpb::EpisodeDef& def, const std::string& planner) {
  mrpb::PluginRegistry registry;
  registry.loadDirectories({kPlugins});
  mrpb::PlannerInstance p(registry.get(planner), mrpb::toPluginRobot(def));
  return mrpb::runEpisode(def, p);
}

// Every logged value but the compute time c, bit for bit.
void expectSameTrajectory(const mrpb::EpisodeResult& a, const mrpb::EpisodeResult& b) {
  EXPECT_EQ(a.outcome, b.outcome);
  ASSERT_EQ(a.log.size(), b.log.size());
  for (std::size_t i = 0; i < a.log.size(); ++i) {
    mrpb::LogRow ra = a.log[i], rb = b.log[i];
    ra.c = rb.c = 0.0;
    ASSERT_EQ(ra, rb) << "row " << i;
  }
  EXPECT_EQ(a.stats, b.stats);
}

// The MRPB scenarios, imported once per process into a scratch folder.
const std::filesystem::path& importedScenarios(const std::filesystem::path& data) {
  static const std::filesystem::path dir = [&] {
    const auto out =
        std::filesystem::temp_directory_path() / ("mrpb-e2e-ompl-" + std::to_string(::getpid()));
    mrpb::importMrpb(data, out);
    return out;
  }();
  return dir;
}

struct MrpbCase {
  const char* planner;
  const char* scenario;
  std::size_t test;  // 0-based
  bool repeat;       // also run it a second time and compare
};

std::string caseName(const ::testing::TestParamInfo<MrpbCase>& info) {
  return std::string(info.param.planner) + "_" + info.param.scenario + "_" +
         std::to_string(info.param.test + 1);
}

class OmplOnMrpb : public ::testing::TestWithParam<MrpbCase> {};

TEST_P(OmplOnMrpb, ReachesTheGoalWithoutCollisionRepeatably) {
  MRPB_REQUIRE_DATA(data);
  const MrpbCase& c = GetParam();
  const mrpb::Scenario scenario =
      mrpb::loadScenario(importedScenarios(data) / (std::string(c.scenario) + ".yaml"));
  const mrpb::EpisodeDef def = mrpb::episodeFromScenario(scenario, c.test);
  const mrpb::EpisodeResult a = run(def, c.planner);
  ASSERT_EQ(a.outcome, mrpb::Outcome::kSuccess) << a.detail;
  EXPECT_TRUE(a.collisions.empty());
  EXPECT_GT(a.metrics.d_o, def.robot.radius);
  if (c.repeat) expectSameTrajectory(a, run(def, c.planner));
}

INSTANTIATE_TEST_SUITE_P(StaticTests, OmplOnMrpb,
                         ::testing::Values(MrpbCase{"ompl_geometric", "office02", 0, false},
                                           MrpbCase{"ompl_geometric", "room02", 0, true},
                                           MrpbCase{"ompl_geometric", "narrow_graph", 0, false},
                                           MrpbCase{"ompl_geometric", "maze", 0, false},
                                           MrpbCase{"ompl_control", "office02", 0, false},
                                           MrpbCase{"ompl_control", "room02", 0, true},
                                           MrpbCase{"ompl_control", "narrow_graph", 0, false},
                                           MrpbCase{"ompl_control", "maze", 0, false},
                                           MrpbCase{"teb_ompl", "room02", 0, true},
                                           MrpbCase{"teb_ompl", "narrow_graph", 0, false},
                                           // stalled at a used-up OMPL path before 2026-12-14
                                           MrpbCase{"teb_ompl", "office01add", 1, false},
                                           // its band laid through a wall seen late, likewise
                                           MrpbCase{"teb_ompl", "office02_partially_unknown", 2,
                                                    false}),
                         caseName);

// A 12 x 3.6 m hall with a pillar in the middle (x 5..6, y 1.2..2.2). The prior map shows the
// gap below the pillar open; in truth a block closes it. The global planner sees only the prior
// (no obstacle layer), so its plan keeps running through the closed gap, and the planner has to
// take the free gap above the pillar.
mrpb::EpisodeDef blockedGapEpisode() {
  constexpr double kRes = 0.05;
  mrpb::OccupancyGrid prior(mrpb::GridInfo{240, 72, kRes, 0.0, 0.0}, mrpb::kOccupancyFree);
  auto fill = [&](mrpb::OccupancyGrid& g, double x0, double y0, double x1, double y1) {
    for (int y = static_cast<int>(y0 / kRes); y < static_cast<int>(y1 / kRes); ++y) {
      for (int x = static_cast<int>(x0 / kRes); x < static_cast<int>(x1 / kRes); ++x) {
        g.at(x, y) = mrpb::kOccupancyOccupied;
      }
    }
  };
  fill(prior, 0.0, 0.0, 12.0, 0.05);
  fill(prior, 0.0, 3.55, 12.0, 3.6);
  fill(prior, 0.0, 0.0, 0.05, 3.6);
  fill(prior, 11.95, 0.0, 12.0, 3.6);
  fill(prior, 5.0, 1.2, 6.0, 2.2);
  mrpb::OccupancyGrid truth = prior;
  fill(truth, 5.0, 0.0, 6.0, 1.2);
  mrpb::EpisodeDef def;
  def.truth = truth;
  def.prior = prior;
  def.start = {1.5, 0.6, 0.0};
  def.goal = {10.5, 0.6, 0.0};
  def.global_costmap.obstacle_layer = false;
  return def;
}

TEST(TebOmpl, TakesTheFreeSideWhenTheGlobalPlanIsBlocked) {
  const mrpb::EpisodeDef def = blockedGapEpisode();
  const mrpb::EpisodeResult r = run(def, "teb_ompl");
  ASSERT_EQ(r.outcome, mrpb::Outcome::kSuccess) << r.detail;
  EXPECT_TRUE(r.collisions.empty());
  double max_y = 0.0;
  for (const mrpb::LogRow& row : r.log) max_y = std::max(max_y, row.y);
  EXPECT_GT(max_y, 2.2);  // above the pillar
}

}  // namespace
