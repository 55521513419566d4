// A plugin binary built against the frozen ABI 1.0 header (tests/abi/v1_0) runs a real episode
// in the current host: what an outside author compiled once must keep working.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mrpb/episode.hpp"
#include "mrpb/episode_setup.hpp"
#include "mrpb/planner_instance.hpp"
#include "mrpb/plugin_loader.hpp"
#include "mrpb/scenario.hpp"
#include "test_scenes.hpp"

namespace {

TEST(AbiV1_0, APluginBuiltAgainstTheFrozenHeaderRunsAnEpisode) {
  mrpb::PluginRegistry registry;
  registry.loadFile(std::filesystem::path(MRPB_ABI_V1_0_PLUGIN));
  const auto type = registry.get("abi_v1_0");
  EXPECT_EQ(type->descriptor().abi_minor, 0u);
  EXPECT_THAT(type->info().features, ::testing::ElementsAre("uses-global-path"));
  ASSERT_NE(type->findParam("lookahead"), nullptr);

  const auto dir = mrpb::testing::freshDir("abi-v1_0");
  mrpb::EpisodeDef def =
      mrpb::episodeFromScenario(mrpb::loadScenario(mrpb::testing::writeCorridorScenario(dir)), 0);
  def.seed = 31;
  mrpb::PlannerInstance planner(
      type, mrpb::toPluginRobot(def),
      mrpb::EpisodeLabel{"abi_v1_0 corridor/test1 seed 31", "corridor", "test1"});
  planner.setParam("lookahead", "0.6");
  const mrpb::EpisodeResult r = mrpb::runEpisode(def, planner, {});
  EXPECT_EQ(r.outcome, mrpb::Outcome::kSuccess) << r.detail;
  EXPECT_TRUE(r.collisions.empty());
  ASSERT_THAT(r.stat_names, ::testing::ElementsAre("calls", "episode_seed"));
  ASSERT_FALSE(r.stats.empty());
  EXPECT_GT(r.stats.back()[0], 10.0);  // its own count of plan() calls
  EXPECT_EQ(r.stats.back()[1], 31.0);  // what the host's episode extension told it in reset()
}

}  // namespace
