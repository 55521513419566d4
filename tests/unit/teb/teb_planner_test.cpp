// TebPlanner over several calls: a warm band that a newly seen thin wall cuts is reset to the
// global plan, as teb_local_planner resets an infeasible band; the objective gap statistic.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "mrpb/teb/feasibility.hpp"
#include "mrpb/teb/ipopt_solver.hpp"
#include "mrpb/teb/nlopt_solver.hpp"
#include "mrpb/teb/teb_planner.hpp"

namespace mrpb::teb {
namespace {

// A fixed 5.5 m square costmap of 0.05 m cells around a robot at rest at the origin, heading +x,
// with the goal 2 m ahead. The wall, once seen, is two cells thick and crosses the straight line
// to the goal at x = 1.2 m; the detour plan passes its upper end.
class ThinWallScene {
 public:
  static constexpr int kCells = 110;
  static constexpr double kResolution = 0.05, kOrigin = -2.75;

  ThinWallScene() : cells_(kCells * kCells, MRPB_COST_FREE) {
    for (double x = 0.0; x <= 2.0 + 1e-9; x += 0.05) straight_.push_back({x, 0.0, 0.0});
    appendLine(detour_, {0.0, 0.0}, {0.8, 0.8});
    appendLine(detour_, {0.8, 0.8}, {1.7, 0.8});
    appendLine(detour_, {1.7, 0.8}, {2.0, 0.0});
    detour_.push_back({2.0, 0.0, 0.0});
  }

  void seeWall() {
    for (int j = 0; j < kCells; ++j) {
      for (int i = 0; i < kCells; ++i) {
        const double x = kOrigin + (i + 0.5) * kResolution, y = kOrigin + (j + 0.5) * kResolution;
        if (x > 1.2 && x < 1.3 && y > -1.0 && y < 0.4) cells_[j * kCells + i] = MRPB_COST_LETHAL;
      }
    }
    path_ = &detour_;
  }

  mrpb_observation observation() const {
    mrpb_observation o{};
    o.struct_size = sizeof(o);
    o.pose = {0.0, 0.0, 0.0};
    o.goal = {2.0, 0.0, 0.0};
    o.local_costmap = {
        sizeof(mrpb_costmap_view), kCells, kCells, kResolution, kOrigin, kOrigin, cells_.data()};
    o.global_path = {sizeof(mrpb_path_view), static_cast<std::uint32_t>(path_->size()),
                     path_->data()};
    return o;
  }

 private:
  static void appendLine(std::vector<mrpb_pose2>& path, Vec2 a, Vec2 b) {
    const int steps = static_cast<int>(std::hypot(b.x - a.x, b.y - a.y) / 0.05);
    for (int k = 0; k < steps; ++k) {
      const double f = static_cast<double>(k) / steps;
      path.push_back({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), 0.0});
    }
  }

  std::vector<std::uint8_t> cells_;
  std::vector<mrpb_pose2> straight_, detour_;
  const std::vector<mrpb_pose2>* path_ = &straight_;
};

double statOf(const TebPlanner& planner, const char* name) {
  for (const Stat& s : planner.stats()) {
    if (std::string(s.name) == name) return s.value;
  }
  ADD_FAILURE() << "no stat " << name;
  return 0.0;
}

TEST(TebPlanner, BandCutByANewWallIsResetToTheGlobalPlan) {
  const TebConfig cfg;
  NloptSolver solver;
  TebPlanner planner(mrpb_robot_default());
  ThinWallScene scene;
  mrpb_command cmd{sizeof(mrpb_command), {}};
  planner.plan(cfg, solver, scene.observation(), cmd);
  ASSERT_TRUE(bandPathFree(scene.observation().local_costmap, planner.band()));
  EXPECT_EQ(statOf(planner, "band_reset"), 0.0);

  // The wall appears across the warm band, beyond the poses the feasibility check looks at: the
  // pose-wise obstacle edges push the poses near it to both sides, so the optimised band still
  // passes through it. The command (from the checked first poses) stands; the band is dropped.
  scene.seeWall();
  planner.plan(cfg, solver, scene.observation(), cmd);
  EXPECT_GT(cmd.velocity.vx, 0.0);
  EXPECT_EQ(statOf(planner, "band_reset"), 1.0);
  EXPECT_TRUE(planner.band().empty());

  // The next call lays the band on the detour, which passes the wall's end.
  planner.plan(cfg, solver, scene.observation(), cmd);
  EXPECT_EQ(statOf(planner, "band_reset"), 0.0);
  ASSERT_FALSE(planner.band().empty());
  EXPECT_TRUE(bandPathFree(scene.observation().local_costmap, planner.band()));
  double top = 0.0;
  for (const Pose2& p : planner.band().poses) top = std::max(top, p.y);
  EXPECT_GT(top, 0.4);  // round the wall's upper end
}

// objective_gap: NaN unless asked for; then the last round's objective against the tight
// reference's on the same problem, which no solver undercuts here.
TEST(TebPlanner, ObjectiveGapIsReportedOnlyWhenAskedFor) {
  ThinWallScene scene;
  NloptSolver nlopt;
  IpoptSolver ipopt;
  for (Solver* solver : std::initializer_list<Solver*>{&nlopt, &ipopt}) {
    TebConfig cfg;
    TebPlanner planner(mrpb_robot_default());
    mrpb_command cmd{sizeof(mrpb_command), {}};
    planner.plan(cfg, *solver, scene.observation(), cmd);
    EXPECT_TRUE(std::isnan(statOf(planner, "objective_gap")));
    cfg.stats_objective_gap = true;
    for (int call = 0; call < 3; ++call) {
      planner.plan(cfg, *solver, scene.observation(), cmd);
      const double gap = statOf(planner, "objective_gap");
      ASSERT_TRUE(std::isfinite(gap)) << "call " << call;
      EXPECT_GE(gap, -1e-9) << "call " << call;
      EXPECT_GT(statOf(planner, "objective"), 0.0);
    }
  }
}

}  // namespace
}  // namespace mrpb::teb
