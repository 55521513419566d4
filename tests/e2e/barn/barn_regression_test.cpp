// The hardest cases the barn suite found (docs/barn.md): each world regenerated from its kind,
// options and seed as scripts/make_barn_suite.sh makes it, and run with the planner under the
// paper preset, as `mrpb suite` runs it. A planner that knows the whole static world must not
// collide in it.
#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "mrpb/episode.hpp"
#include "mrpb/episode_setup.hpp"
#include "mrpb/plugin_loader.hpp"
#include "mrpb/preset.hpp"
#include "mrpb/scenario_generators.hpp"

namespace mrpb {
namespace {

struct Case {
  const char* name;  // the suite's scenario name
  const char* kind;
  double fill;
  int smoothing;
  double density;
  std::uint64_t seed;
  const char* planner;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name << " " << c.planner; }

// Names and seeds as scripts/make_barn_suite.sh gives them: seed 100 x set + world number.
const Case kCases[] = {
    // ompl_geometric hit walls here before its tracker stopped driving rejected arcs and its
    // clearance requirement stopped creeping down (docs/barn.md).
    {"barn_f20_s4_16", "barn", 0.20, 4, 0.0, 616, "ompl_geometric"},
    {"barn_f25_s2_21", "barn", 0.25, 2, 0.0, 721, "ompl_geometric"},
    {"barn_f30_s2_16", "barn", 0.30, 2, 0.0, 1016, "ompl_geometric"},
    {"barn_f30_s4_12", "barn", 0.30, 4, 0.0, 1212, "ompl_geometric"},
    {"pillars_d20_10", "pillars", 0.0, 0, 2.0, 2410, "ompl_geometric"},
    // It hit the side wall here with a requirement of a fifth of a cell beyond the margin.
    {"barn_f25_s3_22", "barn", 0.25, 3, 0.0, 822, "ompl_geometric"},
    // A detour path (its goal walled off) started at the robot and ran behind it; the tracker
    // read the robot's own point as straight ahead and drove into a pillar.
    {"barn_f20_s2_21", "barn", 0.20, 2, 0.0, 421, "ompl_geometric"},
    // teb_ompl's collisions, through the same OMPL clearance requirement.
    {"barn_f30_s2_05", "barn", 0.30, 2, 0.0, 1005, "teb_ompl"},
    {"barn_f30_s2_23", "barn", 0.30, 2, 0.0, 1023, "teb_ompl"},
    // and through its band check, which kept the radius alone.
    {"barn_f25_s3_22", "barn", 0.25, 3, 0.0, 822, "teb_ompl"},
    // No planner reached the goal in this field.
    {"pillars_d20_03", "pillars", 0.0, 0, 2.0, 2403, "dwa"},
};

class BarnRegression : public ::testing::TestWithParam<Case> {
 protected:
  static void SetUpTestSuite() {
    if (registry_.planners().empty()) registry_.loadDirectories({MRPB_PLUGIN_BUILD_DIR});
  }
  static inline PluginRegistry registry_;
};

TEST_P(BarnRegression, NoCollisionInTheKnownStaticWorld) {
  const Case& c = GetParam();
  GenerateDef def;
  def.seed = c.seed;
  def.tests = 1;
  def.name = c.name;
  def.fill_ratio = c.fill;
  def.smoothing = c.smoothing;
  def.density = c.density;
  const GeneratedScenario world = generateScenario(c.kind, def);
  EpisodeSetup setup;
  setup.preset = loadPreset("paper");
  const EpisodeDef episode = episodeFromScenario(world.scenario, 0, setup);
  PlannerInstance planner(registry_.get(c.planner), toPluginRobot(episode));
  for (const auto& [k, v] : presetParams(setup.preset, c.planner)) planner.setParam(k, v);
  const EpisodeResult r = runEpisode(episode, planner);
  // Any end of a planner that ran its course; not a collision, nor a failure to run at all.
  const bool ran = r.outcome == Outcome::kSuccess || r.outcome == Outcome::kTimeout ||
                   r.outcome == Outcome::kNoProgress || r.outcome == Outcome::kAborted;
  EXPECT_TRUE(ran) << c.name << " " << c.planner << ": " << outcomeName(r.outcome) << ", "
                   << r.detail;
}

INSTANTIATE_TEST_SUITE_P(Hardest, BarnRegression, ::testing::ValuesIn(kCases), [](const auto& p) {
  return std::string(p.param.name) + "_" + p.param.planner;
});

}  // namespace
}  // namespace mrpb
