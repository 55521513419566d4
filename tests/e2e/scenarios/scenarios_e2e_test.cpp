// End to end over the scenario files: test 1 of every MRPB scenario (imported into a scratch
// folder) and of every built-in scenario runs with the real DWA plugin to an outcome; in the
// dynamic scenarios the pedestrians reach the laser, d_i and the collision check.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "mrpb/episode.hpp"
#include "mrpb/episode_setup.hpp"
#include "mrpb/laser.hpp"
#include "mrpb/param_file.hpp"
#include "mrpb/plugin_loader.hpp"
#include "mrpb/scenario.hpp"
#include "mrpb/scenario_import.hpp"
#include "mrpb_test_data.hpp"

namespace mrpb {
namespace {

namespace fs = std::filesystem;

const fs::path kPlugins = MRPB_PLUGIN_BUILD_DIR;
const fs::path kTestPlugins = MRPB_TEST_PLUGIN_DIR;
const fs::path kBuiltin = MRPB_TEST_BUILTIN_SCENARIOS;

// The importer's twelve, in its table order.
const char* const kMrpbNames[] = {"office02",
                                  "shopping_mall",
                                  "maze",
                                  "room02",
                                  "office01add",
                                  "narrow_graph",
                                  "track",
                                  "office02_partially_unknown",
                                  "shopping_mall_partially_unknown",
                                  "office02_dynamic",
                                  "shopping_mall_dynamic",
                                  "six_people"};

std::vector<std::string> builtinNames() {
  std::vector<std::string> names;
  for (const fs::path& f : resolveScenarios("builtin", kBuiltin))
    names.push_back(f.stem().string());
  return names;
}

class ScenarioEpisodes : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Several suites share this fixture, and gtest sets each one up in turn.
    if (registry_.planners().empty()) {
      registry_.loadDirectories({kPlugins});
      registry_.loadFile(kTestPlugins / "libtest_two_planners.so");
    }
    const auto data = testing::mrpbDataDir();
    if (!data) return;
    // One folder per process: CTest runs each test in its own process, in parallel.
    imported_ = fs::temp_directory_path() / ("mrpb_scenarios_e2e-" + std::to_string(getpid()));
    fs::remove_all(imported_);
    importMrpb(*data, imported_);
  }
  static void TearDownTestSuite() {
    if (!imported_.empty()) fs::remove_all(imported_);
    imported_.clear();
  }

  static Scenario mrpbScenario(const std::string& name) {
    return loadScenario(imported_ / (name + ".yaml"));
  }
  static EpisodeResult run(const EpisodeDef& def, const std::string& planner,
                           const ParamList& params = {}, const EpisodeHooks& hooks = {}) {
    PlannerInstance p(registry_.get(planner), toPluginRobot(def));
    for (const auto& [k, v] : params) p.setParam(k, v);
    return runEpisode(def, p, hooks);
  }

  static inline PluginRegistry registry_;
  static inline fs::path imported_;
};

// What every episode must show, whatever its outcome.
void expectWellFormed(const Scenario& s, const EpisodeResult& r) {
  const Outcome o = r.outcome;
  EXPECT_TRUE(o != Outcome::kCrash && o != Outcome::kHang && o != Outcome::kPlannerError &&
              o != Outcome::kInvalidCommand)
      << outcomeName(o) << ": " << r.detail;
  EXPECT_FALSE(r.detail.empty());
  ASSERT_FALSE(r.log.empty());
  const Metrics& m = r.metrics;
  EXPECT_EQ(m.n, r.log.size());
  EXPECT_EQ(m.success, o == Outcome::kSuccess);
  for (double v :
       {m.d_o, m.p_o, m.T, m.C, m.f_ps, m.f_vs, m.S, m.f_as, m.jerk, m.angle_over_length,
        m.clearance_mean, m.compute_p50, m.compute_max, m.path_length_ratio, m.spl, m.barn_score}) {
    EXPECT_TRUE(std::isfinite(v)) << v;
  }
  EXPECT_GT(r.shortest_path_length, 0.0);
  for (const LogRow& row : r.log) {
    ASSERT_TRUE(std::isfinite(row.x) && std::isfinite(row.y) && std::isfinite(row.d)) << row.t;
    // d_i includes the people: never beyond the nearest person's surface.
    ASSERT_LE(row.d, row.person_d + 1e-9) << row.t;
  }
  if (s.pedestrians.empty()) {
    EXPECT_TRUE(std::isinf(m.person_d_min));
  } else {
    EXPECT_TRUE(std::isfinite(m.person_d_min));
    EXPECT_TRUE(std::isfinite(r.log.front().person_d));
  }
}

class MrpbScenarioRuns : public ScenarioEpisodes,
                         public ::testing::WithParamInterface<const char*> {};

TEST_P(MrpbScenarioRuns, DwaRunsTestOneToAnOutcome) {
  MRPB_REQUIRE_DATA(data);
  const Scenario s = mrpbScenario(GetParam());
  const EpisodeResult r = run(episodeFromScenario(s, 0), "dwa");
  expectWellFormed(s, r);
}

INSTANTIATE_TEST_SUITE_P(Mrpb, MrpbScenarioRuns, ::testing::ValuesIn(kMrpbNames),
                         [](const auto& p) { return std::string(p.param); });

class BuiltinScenarioRuns : public ScenarioEpisodes,
                            public ::testing::WithParamInterface<std::string> {};

TEST_P(BuiltinScenarioRuns, DwaRunsTestOneToAnOutcome) {
  const Scenario s = loadScenario(resolveScenarios(GetParam(), kBuiltin).at(0));
  const EpisodeResult r = run(episodeFromScenario(s, 0), "dwa");
  expectWellFormed(s, r);
}

INSTANTIATE_TEST_SUITE_P(Builtin, BuiltinScenarioRuns, ::testing::ValuesIn(builtinNames()),
                         [](const auto& p) { return p.param; });

std::vector<PedestrianState> statesAt(const std::vector<Pedestrian>& people, double t) {
  std::vector<PedestrianState> states;
  for (const Pedestrian& p : people) states.push_back({p.positionAt(t), p.velocityAt(t), p.radius});
  return states;
}

// Every beam the episode's scan has shorter than a scan of the same pose without people ends on
// a person's disc; no beam is longer; and the people were seen.
TEST_F(ScenarioEpisodes, PedestriansAppearInTheScans) {
  MRPB_REQUIRE_DATA(data);
  const Scenario s = mrpbScenario("six_people");
  EpisodeDef def = episodeFromScenario(s, 0);
  def.time_limit = 30.0;
  const Laser bare(def.laser, def.truth);
  LaserScan without;
  int calls = 0, shortened = 0;
  EpisodeHooks hooks;
  hooks.on_call = [&](const CallView& view) {
    const mrpb_observation& o = view.observation;
    const Pose2 sensor{o.scan.sensor_pose.x, o.scan.sensor_pose.y, o.scan.sensor_pose.theta};
    bare.scan(sensor, {}, without);
    const std::vector<PedestrianState> people = statesAt(s.pedestrians, o.time);
    ++calls;
    ASSERT_EQ(o.scan.count, without.ranges.size());
    for (std::size_t i = 0; i < without.ranges.size(); ++i) {
      const double with = o.scan.ranges[i];
      ASSERT_LE(with, without.ranges[i] + 1e-6) << "beam " << i << " at t = " << o.time;
      if (with >= without.ranges[i] - 0.05) continue;
      ++shortened;
      const double a = sensor.theta + without.angleOf(i);
      const Vec2 hit{sensor.x + with * std::cos(a), sensor.y + with * std::sin(a)};
      double gap = INFINITY;
      for (const PedestrianState& p : people)
        gap = std::min(gap,
                       std::abs(std::hypot(hit.x - p.position.x, hit.y - p.position.y) - p.radius));
      ASSERT_LT(gap, 0.05) << "beam " << i << " at t = " << o.time;
    }
  };
  const EpisodeResult r = run(def, "dwa", {}, hooks);
  EXPECT_GT(calls, 10);
  EXPECT_GT(shortened, calls);  // six people in an open space: several beams per scan on them
  EXPECT_LT(r.metrics.person_d_min, 3.0);
}

// A robot that stands on a person's path, where that person will be 8 s into the script: the
// person walks into it, and the episode ends as a pedestrian collision.
TEST_F(ScenarioEpisodes, APersonWalkingIntoAStoppedRobotIsAPedestrianCollision) {
  MRPB_REQUIRE_DATA(data);
  const Scenario s = mrpbScenario("office02_dynamic");
  EpisodeDef def = episodeFromScenario(s, 0);
  const Vec2 there = s.pedestrians.at(0).positionAt(8.0);
  def.start = {there.x, there.y, 0.0};
  const EpisodeResult r = run(def, "forward_cxx", {{"speed", "0.0"}});
  ASSERT_EQ(r.outcome, Outcome::kCollision) << r.detail;
  ASSERT_FALSE(r.collisions.empty());
  EXPECT_EQ(r.collisions.front().kind, CollisionEvent::Kind::kPedestrian);
  EXPECT_LT(r.collisions.front().time, 8.0);
  EXPECT_LT(r.metrics.person_d_min, 0.2);  // the robot centre is within its 0.17 m radius
  EXPECT_LE(r.metrics.d_o, r.metrics.person_d_min + 1e-9);
  for (const LogRow& row : r.log) {
    EXPECT_NEAR(row.x, there.x, 1e-9);  // the robot never moved
    EXPECT_LE(row.d, row.person_d + 1e-9);
  }
}

}  // namespace
}  // namespace mrpb
