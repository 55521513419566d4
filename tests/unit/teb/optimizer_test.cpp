// The inner solvers on a band in the corridor scene: the objective drops, and the optimised
// band keeps the (soft) limits.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "corridor_band.hpp"
#include "mrpb/teb/ipopt_solver.hpp"
#include "mrpb/teb/nlopt_solver.hpp"
#include "mrpb/teb/optimizer.hpp"

namespace mrpb::teb {
namespace {

// Ipopt's two Hessians; NLopt's default, its L-BFGS on the band's own variables (the old
// default), and its other algorithms in the whitened variables.
enum SolverKind {
  kIpoptGaussNewton,
  kIpoptLimitedMemory,
  kNloptDefault,
  kNloptLbfgsDirect,
  kNloptSlsqp,
  kNloptAuglag,
  kNloptTnewton,
  kNloptMma,
  kNloptCcsaq,
  kNloptVar2,
};

std::unique_ptr<Solver> makeSolver(int kind) {
  if (kind == kIpoptGaussNewton || kind == kIpoptLimitedMemory) {
    auto s = std::make_unique<IpoptSolver>();
    IpoptDef def;
    def.limited_memory = kind == kIpoptLimitedMemory;
    s->configure(def);
    return s;
  }
  static constexpr NloptAlgorithm kAlgorithms[] = {
      NloptAlgorithm::kLbfgs,  NloptAlgorithm::kLbfgs,   NloptAlgorithm::kSlsqp,
      NloptAlgorithm::kAuglag, NloptAlgorithm::kTnewton, NloptAlgorithm::kMma,
      NloptAlgorithm::kCcsaq,  NloptAlgorithm::kVar2};
  auto s = std::make_unique<NloptSolver>();
  NloptDef def;
  def.algorithm = kAlgorithms[kind - kNloptDefault];
  if (kind == kNloptLbfgsDirect) {
    def.gauss_newton = false;
    def.evaluation_factor = 3.0;
  }
  s->configure(def);
  return s;
}

class EverySolver : public ::testing::TestWithParam<int> {
 protected:
  std::unique_ptr<Solver> solver() const { return makeSolver(GetParam()); }
};

// The full scheme's limits hold for each planner's solvers (Ipopt's two Hessians; NLopt's
// default, its old default and SLSQP and AUGLAG, selectable before); after four rounds of 10
// evaluations LD_TNEWTON and LD_MMA still leave segments of the band 1.5 and 1.9 times over the
// turn-rate limit.
class BothSolvers : public EverySolver {};

TEST_P(EverySolver, OneRoundLowersTheObjectiveOnAFixedBand) {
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
  static const char* const kNames[] = {
      "IpoptGaussNewton", "IpoptLimitedMemory", "NloptDefault", "NloptLbfgsDirect", "NloptSlsqp",
      "NloptAuglag",      "NloptTnewton",       "NloptMma",     "NloptCcsaq",       "NloptVar2"};
  return kNames[param.param];
}

INSTANTIATE_TEST_SUITE_P(Solvers, EverySolver, ::testing::Range(0, kNloptVar2 + 1), solverName);
INSTANTIATE_TEST_SUITE_P(Solvers, BothSolvers, ::testing::Range(0, kNloptAuglag + 1), solverName);

}  // namespace
}  // namespace mrpb::teb
