// Both inner solvers on a band in the corridor scene: the objective drops, and the optimised
// band keeps the (soft) limits.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "mrpb/teb/corridor_scene.hpp"
#include "mrpb/teb/ipopt_solver.hpp"
#include "mrpb/teb/nlopt_solver.hpp"
#include "mrpb/teb/obstacles.hpp"
#include "mrpb/teb/optimizer.hpp"
#include "mrpb/teb/plan_window.hpp"

namespace mrpb::teb {
namespace {

struct CorridorBand {
  testing::CorridorScene scene;
  TebConfig cfg;
  Band band;
  std::vector<Vec2> obstacles;
  Pose2 robot{0.0, 0.0, 0.0};

  CorridorBand() {
    std::vector<Pose2> plan;
    for (const mrpb_pose2& p : scene.path()) plan.push_back({p.x, p.y, p.theta});
    const PlanWindow w = planWindow(plan, robot, {3.0, 2.75, true});
    band = initBandFromPlan(w.poses, {cfg.max_vel_x, cfg.max_vel_theta, true, false, 3, 1e-3});
    autoResize(band, cfg.dt_ref, cfg.dt_hysteresis, cfg.min_samples, cfg.max_samples, false);
    obstacles = costmapObstacles(scene.observation().local_costmap, robot, 1.5);
  }
  ProblemInputs inputs() const { return {obstacles, {}, {}, {0.3, 0.1}}; }
  double objective(const Band& b) const {
    const Problem p(cfg, b, inputs(), 1.0);
    const std::vector<double> z = p.variables(b);
    return p.evaluate(z.data(), nullptr, nullptr);
  }
};

enum SolverKind { kIpoptGaussNewton, kIpoptLimitedMemory, kNloptLbfgs, kNloptSlsqp, kNloptAuglag };

std::unique_ptr<Solver> makeSolver(int kind) {
  if (kind == kIpoptGaussNewton || kind == kIpoptLimitedMemory) {
    auto s = std::make_unique<IpoptSolver>();
    IpoptDef def;
    def.limited_memory = kind == kIpoptLimitedMemory;
    s->configure(def);
    return s;
  }
  auto s = std::make_unique<NloptSolver>();
  NloptDef def;
  def.algorithm = kind == kNloptSlsqp    ? NloptAlgorithm::kSlsqp
                  : kind == kNloptAuglag ? NloptAlgorithm::kAuglag
                                         : NloptAlgorithm::kLbfgs;
  s->configure(def);
  return s;
}

class BothSolvers : public ::testing::TestWithParam<int> {
 protected:
  std::unique_ptr<Solver> solver() const { return makeSolver(GetParam()); }
};

TEST_P(BothSolvers, OneRoundLowersTheObjectiveOnAFixedBand) {
  CorridorBand c;
  c.cfg.teb_autosize = false;
  c.cfg.no_outer_iterations = 1;
  const double before = c.objective(c.band);
  Band band = c.band;
  const OptimizeReport r = optimizeBand(band, c.cfg, c.inputs(), *solver());
  ASSERT_TRUE(r.ok) << "status " << r.status;
  EXPECT_GT(r.iterations, 0);
  EXPECT_EQ(band.size(), c.band.size());
  const double after = c.objective(band);
  EXPECT_LT(after, before);
  EXPECT_NEAR(r.objective, after, 1e-6 * after);
}

TEST_P(BothSolvers, TheFullSchemeKeepsTheBandWithinItsLimits) {
  CorridorBand c;
  Band band = c.band;
  const OptimizeReport r = optimizeBand(band, c.cfg, c.inputs(), *solver());
  ASSERT_TRUE(r.ok) << "status " << r.status;
  ASSERT_GE(band.size(), 3);
  EXPECT_EQ(band.poses.front().x, c.band.poses.front().x);
  EXPECT_EQ(band.poses.back().y, c.band.poses.back().y);
  for (int i = 0; i + 1 < band.size(); ++i) {
    const Pose2& a = band.poses[i];
    const Pose2& b = band.poses[i + 1];
    const double dt = band.dts[i];
    ASSERT_GE(dt, c.cfg.dt_min);
    const double v = std::hypot(b.x - a.x, b.y - a.y) / dt;
    const double w = std::abs(normalizeAngle(b.theta - a.theta)) / dt;
    // Soft limits: violations are priced, not forbidden. The first segment, which the command
    // comes from, stays near them; later ones, pushed by the obstacle terms, within a third.
    const double slack = i == 0 ? 1.05 : 1.35;
    EXPECT_LE(v, slack * c.cfg.max_vel_x) << "segment " << i;
    EXPECT_LE(w, slack * c.cfg.max_vel_theta) << "segment " << i;
    // Non-holonomic: the heading follows the segment.
    const double nh = (std::cos(a.theta) + std::cos(b.theta)) * (b.y - a.y) -
                      (std::sin(a.theta) + std::sin(b.theta)) * (b.x - a.x);
    EXPECT_LT(std::abs(nh), 0.05) << "segment " << i;
  }
  for (const Pose2& p : band.poses) {
    EXPECT_FALSE(testing::CorridorScene::occupied(p.x, p.y));
  }
}

std::string solverName(const ::testing::TestParamInfo<int>& param) {
  static const char* const kNames[] = {"IpoptGaussNewton", "IpoptLimitedMemory", "NloptLbfgs",
                                       "NloptSlsqp", "NloptAuglag"};
  return kNames[param.param];
}

INSTANTIATE_TEST_SUITE_P(Solvers, BothSolvers,
                         ::testing::Values(kIpoptGaussNewton, kIpoptLimitedMemory, kNloptLbfgs,
                                           kNloptSlsqp, kNloptAuglag),
                         solverName);

}  // namespace
}  // namespace mrpb::teb
