// End to end: real episodes on the MRPB scenarios (by map and poses) and on small made-up scenes,
// through the real plugins, the loader and the episode runner.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "mrpb/episode.hpp"
#include "mrpb/episode_setup.hpp"
#include "mrpb/error.hpp"
#include "mrpb/map_io.hpp"
#include "mrpb/observation_log.hpp"
#include "mrpb/param_file.hpp"
#include "mrpb/plugin_loader.hpp"
#include "mrpb/scenario.hpp"
#include "mrpb/surface_distance.hpp"
#include "mrpb/world.hpp"
#include "mrpb_test_data.hpp"
#include "pillar_fields.hpp"
#include "synthetic_grids.hpp"
#include "test_scenes.hpp"

namespace {

const std::filesystem::path kPlugins = MRPB_PLUGIN_BUILD_DIR;
const std::filesystem::path kTestPlugins = MRPB_TEST_PLUGIN_DIR;

struct MrpbTest {
  const char* map;
  mrpb::Pose2 start, goal;  // from map10cm/<map>/config.txt
};

mrpb::EpisodeDef mrpbEpisode(const std::filesystem::path& data, const MrpbTest& t) {
  mrpb::EpisodeDef def;
  def.truth = mrpb::loadMap(data / "maps" / t.map / "map.yaml");
  def.prior = mrpb::loadMap(data / "map10cm" / t.map / "map.yaml");
  def.start = t.start;
  def.goal = t.goal;
  return def;
}

class ClosedLoop : public ::testing::Test {
 protected:
  void SetUp() override {
    registry.loadDirectories({kPlugins});
    registry.loadFile(kTestPlugins / "libtest_two_planners.so");
    registry.loadFile(kTestPlugins / "libtest_nan.so");
    registry.loadFile(kTestPlugins / "libtest_no_command.so");
  }
  mrpb::EpisodeResult run(const mrpb::EpisodeDef& def, const std::string& planner,
                          const mrpb::ParamList& params = {},
                          const mrpb::EpisodeHooks& hooks = {}) {
    mrpb::PlannerInstance p(registry.get(planner), mrpb::toPluginRobot(def));
    for (const auto& [k, v] : params) p.setParam(k, v);
    return mrpb::runEpisode(def, p, hooks);
  }
  mrpb::EpisodeDef corridor() {
    auto dir = mrpb::testing::freshDir("closed-loop");
    return mrpb::episodeFromScenario(mrpb::loadScenario(mrpb::testing::writeCorridorScenario(dir)),
                                     0);
  }
  mrpb::PluginRegistry registry;
};

class DwaOnMrpb : public ClosedLoop, public ::testing::WithParamInterface<MrpbTest> {};

TEST_P(DwaOnMrpb, ReachesTheGoalSafelyInPlausibleTime) {
  MRPB_REQUIRE_DATA(data);
  const mrpb::EpisodeResult r = run(mrpbEpisode(data, GetParam()), "dwa");
  ASSERT_EQ(r.outcome, mrpb::Outcome::kSuccess) << r.detail;
  EXPECT_TRUE(r.collisions.empty());
  EXPECT_GT(r.metrics.d_o, 0.17);
  EXPECT_GT(r.metrics.T, r.shortest_path_length / 0.55);
  EXPECT_LT(r.metrics.T, 2.0 * r.shortest_path_length / 0.55);
  EXPECT_GT(r.metrics.S, 0.9 * r.shortest_path_length);
  EXPECT_GT(r.metrics.C, 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    StaticTests, DwaOnMrpb,
    ::testing::Values(MrpbTest{"office02", {-12.547, 8.542, 0.0}, {13.059, 1.702, 0.0}},
                      MrpbTest{"maze", {0.630, 5.903, 3.142}, {-10.809, 10.942, 3.142}},  // test 2
                      MrpbTest{"narrow_graph", {3.902, -5.128, 1.571}, {4.564, -0.358, -1.571}}),
    [](const auto& p) { return std::string(p.param.map); });

const MrpbTest kRoom02Test{"room02", {3.395, 6.140, 0.0}, {-4.187, -3.091, -3.140}};

// Every logged row of two episodes, bit for bit.
void expectSameLog(const mrpb::EpisodeResult& a, const mrpb::EpisodeResult& b) {
  ASSERT_EQ(a.log.size(), b.log.size());
  for (std::size_t i = 0; i < a.log.size(); ++i) {
    EXPECT_EQ(a.log[i].x, b.log[i].x);
    EXPECT_EQ(a.log[i].y, b.log[i].y);
    EXPECT_EQ(a.log[i].theta, b.log[i].theta);
    EXPECT_EQ(a.log[i].v, b.log[i].v);
    EXPECT_EQ(a.log[i].d, b.log[i].d);
    EXPECT_EQ(a.log[i].d_mrpb, b.log[i].d_mrpb);
  }
}

TEST_F(ClosedLoop, SameSeedGivesTheSameTrajectoryBitForBit) {
  MRPB_REQUIRE_DATA(data);
  expectSameLog(run(mrpbEpisode(data, kRoom02Test), "dwa"),
                run(mrpbEpisode(data, kRoom02Test), "dwa"));
}

// What a suite does: one scene built from the truth, shared by the episodes on it, which leave
// the truth's cells to the scene.
TEST_F(ClosedLoop, AGivenSceneGivesTheTrajectoryTheEpisodeBuildsItself) {
  MRPB_REQUIRE_DATA(data);
  mrpb::EpisodeDef shared = mrpbEpisode(data, kRoom02Test);
  shared.scene = std::make_shared<const mrpb::EpisodeScene>(shared.truth);
  mrpb::EpisodeDef cellless = shared;
  cellless.truth = {};
  const mrpb::EpisodeResult a = run(mrpbEpisode(data, kRoom02Test), "dwa");
  ASSERT_EQ(a.outcome, mrpb::Outcome::kSuccess) << a.detail;
  for (const mrpb::EpisodeDef* def : {&shared, &cellless}) {
    const mrpb::EpisodeResult b = run(*def, "dwa");
    EXPECT_EQ(a.shortest_path_length, b.shortest_path_length);
    expectSameLog(a, b);
  }
}

TEST_F(ClosedLoop, ASceneBuiltFromAnotherMapIsRefused) {
  mrpb::EpisodeDef def = corridor();
  mrpb::OccupancyGrid other = def.truth;
  std::int8_t& cell = other.data[other.data.size() / 2];
  cell = cell == 100 ? 0 : 100;
  def.scene = std::make_shared<const mrpb::EpisodeScene>(other);
  EXPECT_THAT([&] { run(def, "pure_pursuit_c"); },
              ::testing::ThrowsMessage<mrpb::Error>(::testing::HasSubstr("another truth map")));
  def.scene = std::make_shared<const mrpb::EpisodeScene>(def.truth);
  EXPECT_EQ(run(def, "pure_pursuit_c").outcome, mrpb::Outcome::kSuccess);
}

TEST_F(ClosedLoop, ThePlainCPluginDrivesAnEpisode) {
  const mrpb::EpisodeResult r = run(corridor(), "pure_pursuit_c");
  EXPECT_EQ(r.outcome, mrpb::Outcome::kSuccess) << r.detail;
  EXPECT_GT(r.metrics.S, 5.5);
}

TEST_F(ClosedLoop, DrivingIntoAWallIsACollision) {
  mrpb::EpisodeDef def = corridor();
  def.start.theta = 1.5708;  // facing the side wall
  const mrpb::EpisodeResult r = run(def, "forward_cxx");
  EXPECT_EQ(r.outcome, mrpb::Outcome::kCollision);
  ASSERT_FALSE(r.collisions.empty());
  EXPECT_EQ(r.collisions.front().kind, mrpb::CollisionEvent::Kind::kStatic);
}

// The clearance is measured at every world step on the obstacle surface Box2D collides with, so
// an episode that ends in a collision has d_o at the radius, within Box2D's slop, however far the
// robot drove between two calls; MRPB's own value (cell centres, at the calls) is never below it.
TEST_F(ClosedLoop, EveryCollisionEpisodeHasItsClearanceAtTheRadius) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> pos(0.6, 7.4), heading(-3.14159, 3.14159);
  int collisions = 0;
  for (unsigned seed = 0; seed < 30; ++seed) {
    mrpb::EpisodeDef def;
    def.truth = def.prior = mrpb::testing::pillarField(seed);
    const mrpb::SurfaceDistance surface(def.truth);
    do {
      def.start = {pos(rng), pos(rng), heading(rng)};
      def.goal = {pos(rng), pos(rng), 0.0};
    } while (surface.distance({def.start.x, def.start.y}) < 0.25 ||
             surface.distance({def.goal.x, def.goal.y}) < 0.25);
    def.time_limit = 60.0;
    const mrpb::EpisodeResult r = run(def, "forward_cxx", {{"speed", "0.55"}});
    if (r.outcome != mrpb::Outcome::kCollision) continue;
    ++collisions;
    EXPECT_LE(r.metrics.d_o, def.robot.radius + mrpb::kContactSlop) << "seed " << seed;
    EXPECT_GT(r.metrics.d_o, def.robot.radius - 0.02) << "seed " << seed;
    EXPECT_LE(r.metrics.d_o, r.metrics.d_o_mrpb) << "seed " << seed;
  }
  EXPECT_GE(collisions, 20);
}

// move_base as MRPB ran it: 15 s without a command, then a conservative reset, a full turn in
// place and an aggressive reset (each after the controller fails again), then the goal is
// aborted; no plan() call happens while a recovery runs.
TEST_F(ClosedLoop, SupervisionRunsTheRecoveriesThenAbortsTheGoal) {
  mrpb::EpisodeDef def = corridor();
  def.supervision.enabled = true;
  const mrpb::EpisodeResult r = run(def, "test_no_command");
  ASSERT_EQ(r.outcome, mrpb::Outcome::kAborted) << r.detail;
  ASSERT_EQ(r.recoveries.size(), 3u);
  using R = mrpb::SupervisionDef::Recovery;
  EXPECT_EQ(r.recoveries[0].recovery, R::kConservativeReset);
  EXPECT_EQ(r.recoveries[1].recovery, R::kRotate);
  EXPECT_EQ(r.recoveries[2].recovery, R::kAggressiveReset);
  // Two calls drive (0.4 s), then the patience runs from the last valid command at 0.2 s.
  EXPECT_NEAR(r.recoveries[0].time, 15.4, 0.21);
  const double turn = r.recoveries[2].time - r.recoveries[1].time;
  EXPECT_GT(turn, 2.0 * 3.14159 / def.robot.omega_max) << "a full turn at most 1 rad/s";
  EXPECT_LT(turn, 12.0);
  for (std::size_t i = 1; i < r.log.size(); ++i) {
    const bool spans_the_turn =
        r.log[i - 1].t < r.recoveries[1].time && r.log[i].t > r.recoveries[1].time;
    if (spans_the_turn) {
      EXPECT_GT(r.log[i].t - r.log[i - 1].t, 6.0);
    }
  }
  def.supervision.enabled = false;
  EXPECT_EQ(run(def, "test_no_command").outcome, mrpb::Outcome::kNoProgress);
}

// Noise is part of the episode's definition: the same seed gives the same trajectory, another
// seed another one, and zero noise the noiseless episode.
TEST_F(ClosedLoop, NoiseIsSeeded) {
  mrpb::EpisodeDef def = corridor();
  const mrpb::EpisodeResult clean = run(def, "pure_pursuit_c");
  def.noise = {.laser_range = 0.02, .pose_xy = 0.03, .pose_yaw = 0.02};
  const mrpb::EpisodeResult a = run(def, "pure_pursuit_c");
  const mrpb::EpisodeResult b = run(def, "pure_pursuit_c");
  def.seed = 2;
  const mrpb::EpisodeResult c = run(def, "pure_pursuit_c");
  ASSERT_EQ(a.log.size(), b.log.size());
  for (std::size_t i = 0; i < a.log.size(); ++i) ASSERT_EQ(a.log[i].x, b.log[i].x) << i;
  const auto differ = [](const mrpb::EpisodeResult& p, const mrpb::EpisodeResult& q) {
    for (std::size_t i = 0; i < std::min(p.log.size(), q.log.size()); ++i)
      if (p.log[i].y != q.log[i].y) return true;
    return p.log.size() != q.log.size();
  };
  EXPECT_TRUE(differ(a, c));
  EXPECT_TRUE(differ(a, clean));
  // The log is the robot's true motion, not the noisy pose the stack saw: its polyline S stays
  // the world-step path (a noisy pose would add about 4 cm a call).
  EXPECT_NEAR(a.metrics.S, a.metrics.travelled, 0.01 * a.metrics.travelled);
  def.noise = {};
  const mrpb::EpisodeResult quiet = run(def, "pure_pursuit_c");
  EXPECT_FALSE(differ(quiet, clean));
}

// With a fixed latency of one period the command of the call at t acts from t + 0.2 s on: a
// planner that always says the same drives exactly the trajectory of no latency, one call later.
TEST_F(ClosedLoop, AFixedLatencyShiftsTheTrajectoryByExactlyItself) {
  mrpb::EpisodeDef def = corridor();
  const mrpb::EpisodeResult now = run(def, "forward_cxx");
  def.latency = {mrpb::LatencyDef::Kind::kFixed, 0.2};
  const mrpb::EpisodeResult later = run(def, "forward_cxx");
  ASSERT_GT(now.log.size(), 20u);
  EXPECT_EQ(later.skipped_periods, 0);
  EXPECT_EQ(later.log[1].x, now.log[0].x);  // still at rest
  for (std::size_t k = 1; k + 1 < now.log.size() && k + 1 < later.log.size(); ++k) {
    EXPECT_EQ(later.log[k + 1].x, now.log[k].x) << "call " << k;
    EXPECT_EQ(later.log[k + 1].v, now.log[k].v) << "call " << k;
  }
}

// A latency beyond the period skips the periods it spans: with 0.5 s, the calls come every
// 0.6 s, two periods are skipped per call, and the robot starts 0.5 s late.
TEST_F(ClosedLoop, ALatencyBeyondThePeriodSkipsPeriods) {
  mrpb::EpisodeDef def = corridor();
  def.latency = {mrpb::LatencyDef::Kind::kFixed, 0.5};
  const mrpb::EpisodeResult r = run(def, "forward_cxx");
  ASSERT_GT(r.log.size(), 5u);
  for (std::size_t k = 1; k < r.log.size(); ++k)
    EXPECT_NEAR(r.log[k].t - r.log[k - 1].t, 0.6, 1e-9) << "call " << k;
  EXPECT_EQ(r.skipped_periods, 2 * static_cast<int>(r.log.size()));
  EXPECT_GT(r.log[1].x, r.log[0].x);                     // it moved from 0.5 s on,
  EXPECT_LT(r.log[1].x, r.log[0].x + 0.1 * 0.3 + 1e-9);  // for 0.1 s at most at 0.3 m/s
}

TEST_F(ClosedLoop, APedestrianWalkingIntoTheRobotIsAPedestrianCollision) {
  mrpb::EpisodeDef def = corridor();
  def.start = {4.0, 1.5, 0.0};
  def.pedestrians.push_back({"walker", 0.25, false, {{0.0, {6.0, 1.5}}, {10.0, {1.0, 1.5}}}});
  const mrpb::EpisodeResult r = run(def, "forward_cxx", {{"speed", "0.0"}});
  ASSERT_EQ(r.outcome, mrpb::Outcome::kCollision) << r.detail;
  EXPECT_EQ(r.collisions.front().kind, mrpb::CollisionEvent::Kind::kPedestrian);
  EXPECT_LT(r.metrics.person_d_min, 0.5);  // the pedestrian is in d_i
  EXPECT_LT(r.metrics.ttc_min, 5.0);
}

TEST_F(ClosedLoop, StandingStillEndsAsNoProgress) {
  const mrpb::EpisodeResult r = run(corridor(), "forward_cxx", {{"speed", "0.0"}});
  EXPECT_EQ(r.outcome, mrpb::Outcome::kNoProgress);
  EXPECT_NEAR(r.log.back().t, 15.0, 0.21);
  EXPECT_THAT(r.detail, ::testing::HasSubstr("no progress toward the goal for 15"));
}

// A robot that stops within the position tolerance but turned the wrong way is told how far off
// it is in both, not only "no progress".
TEST_F(ClosedLoop, StoppingBesideTheGoalTurnedAwaySaysHowFarOffItIs) {
  mrpb::EpisodeDef def = corridor();
  def.start = {def.goal.x - 0.1, def.goal.y, def.goal.theta + 1.0};
  const mrpb::EpisodeResult r = run(def, "forward_cxx", {{"speed", "0.0"}});
  ASSERT_EQ(r.outcome, mrpb::Outcome::kNoProgress) << r.detail;
  EXPECT_THAT(r.detail, ::testing::HasSubstr(
                            "; stopped 0.100 m and 1.000 rad from the goal (tolerances 0.2 m, "
                            "0.1 rad)"));
}

// A 16 x 10 m room whose middle band is unknown in the prior; the truth has a wall across it
// with a gap at the bottom. The straight plan runs into the wall; the plan that goes round it is
// 8 m longer and takes longer than the 15 s progress window to get back below the first one.
mrpb::EpisodeDef hiddenWallEpisode() {
  mrpb::EpisodeDef def;
  def.truth = mrpb::testing::makeMap(160, 100, 0.1, mrpb::kOccupancyFree);
  def.prior = def.truth;
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 160; ++x) {
      const bool border = x == 0 || y == 0 || x == 159 || y == 99;
      if (border) def.truth.at(x, y) = def.prior.at(x, y) = mrpb::kOccupancyOccupied;
      if (y >= 15 && (x == 80 || x == 81)) def.truth.at(x, y) = mrpb::kOccupancyOccupied;
      if (!border && x >= 50 && x < 110) def.prior.at(x, y) = mrpb::kOccupancyUnknown;
    }
  }
  def.start = {1.0, 8.0, 0.0};
  def.goal = {15.0, 8.0, 0.0};
  return def;
}

TEST_F(ClosedLoop, ARouteThatGrowsWhenAWallIsSeenIsNotALackOfProgress) {
  const mrpb::EpisodeResult r = run(hiddenWallEpisode(), "pure_pursuit_c");
  EXPECT_EQ(r.outcome, mrpb::Outcome::kSuccess) << r.detail;
  EXPECT_GT(r.metrics.S, 20.0);  // it went round the wall
}

TEST_F(ClosedLoop, TheTimeLimitEndsAnEpisode) {
  mrpb::EpisodeDef def = corridor();
  def.time_limit = 3.0;
  const mrpb::EpisodeResult r = run(def, "forward_cxx", {{"speed", "0.1"}});
  EXPECT_EQ(r.outcome, mrpb::Outcome::kTimeout);
  EXPECT_EQ(r.log.size(), 15u);
}

TEST_F(ClosedLoop, ANanCommandIsRecordedAndEndsTheEpisode) {
  const mrpb::EpisodeResult r = run(corridor(), "test_nan");
  EXPECT_EQ(r.outcome, mrpb::Outcome::kInvalidCommand);
  EXPECT_EQ(r.log.size(), 3u);
}

TEST_F(ClosedLoop, AnExceptionInThePluginIsAPlannerError) {
  const mrpb::EpisodeResult r = run(corridor(), "throwing_cxx");
  EXPECT_EQ(r.outcome, mrpb::Outcome::kPlannerError);
  EXPECT_THAT(r.detail, ::testing::HasSubstr("solver exploded"));
}

TEST_F(ClosedLoop, CommandsBeyondTheLimitsAreCounted) {
  mrpb::EpisodeDef def = corridor();
  def.time_limit = 2.0;
  const mrpb::EpisodeResult r = run(def, "forward_cxx", {{"speed", "0.9"}});  // above 0.55 m/s
  EXPECT_EQ(r.limit_violations, static_cast<int>(r.log.size()));
  EXPECT_LE(r.log.back().v, 0.55 + 1e-9);
}

TEST_F(ClosedLoop, RecordedObservationsRoundTripThroughAFile) {
  mrpb::ObservationLog log;
  mrpb::EpisodeHooks hooks;
  hooks.on_call = [&](const mrpb::CallView& c) { log.add(c); };
  const mrpb::EpisodeResult r = run(corridor(), "pure_pursuit_c", {}, hooks);
  ASSERT_EQ(log.size(), r.log.size());
  auto dir = mrpb::testing::freshDir("obs");
  log.save(dir / "obs.bin");
  const mrpb::ObservationLog back = mrpb::ObservationLog::load(dir / "obs.bin");
  ASSERT_EQ(back.size(), log.size());
  EXPECT_FALSE(back.newGlobalPath(0).empty());  // the first call follows the first plan
  const mrpb_observation a = log.observation(5), b = back.observation(5);
  EXPECT_EQ(a.pose.x, b.pose.x);
  EXPECT_EQ(a.scan.count, b.scan.count);
  EXPECT_EQ(a.scan.ranges[500], b.scan.ranges[500]);
  EXPECT_EQ(a.local_costmap.width, b.local_costmap.width);
  EXPECT_EQ(0, std::memcmp(a.local_costmap.data, b.local_costmap.data,
                           a.local_costmap.width * a.local_costmap.height));
  EXPECT_EQ(a.global_path.count, b.global_path.count);
}

}  // namespace

// Box2D asserts (aborting the process) on a non-finite or huge float; an episode definition
// built by code, not read from a file, is checked before the world is made, and a finite yaw of
// any size is simply wrapped.
TEST_F(ClosedLoop, NonFinitePosesAreAnErrorAndHugeYawsAreWrapped) {
  mrpb::EpisodeDef def = corridor();
  const mrpb::Pose2 start = def.start;
  def.start.x = std::nan("");
  EXPECT_THROW(run(def, "forward_cxx"), mrpb::Error);
  def.start = start;
  def.goal.y = 1e300;
  EXPECT_THROW(run(def, "forward_cxx"), mrpb::Error);
  def.goal = start;
  def.goal.x += 0.5;
  def.start.theta = 1e300;
  def.goal.theta = -1e300;
  const mrpb::EpisodeResult r = run(def, "forward_cxx");
  EXPECT_FALSE(r.log.empty()) << r.detail;
}
