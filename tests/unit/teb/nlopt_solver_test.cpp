// teb_nlopt's solver on the corridor band: its default reaches the tight reference's objective
// where the old default (L-BFGS on the band's variables, 3 evaluations per inner iteration) did
// not, and it keeps the round's evaluation budget.
#include "mrpb/teb/nlopt_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "corridor_band.hpp"
#include "mrpb/teb/optimizer.hpp"
#include "mrpb/teb/reference_solve.hpp"

namespace mrpb::teb {
namespace {

NloptDef oldDefault() {
  NloptDef def;
  def.gauss_newton = false;
  def.evaluation_factor = 3.0;
  return def;
}

struct OneRound : CorridorBand {
  Problem problem{cfg, band, inputs(), 1.0};
  std::vector<double> z0 = problem.variables(band);
  double reference = 0.0;

  OneRound() {
    std::vector<double> z = z0;
    const SolveReport r = ReferenceSolve().solve(problem, z);
    EXPECT_TRUE(r.ok);
    reference = r.objective;
  }
  SolveReport solve(const NloptDef& def, int inner, std::vector<double>& z) {
    NloptSolver solver;
    solver.configure(def);
    z = z0;
    return solver.solve(problem, z, inner);
  }
  double gap(const NloptDef& def, int inner) {
    std::vector<double> z;
    const SolveReport r = solve(def, inner, z);
    EXPECT_TRUE(r.ok);
    EXPECT_NEAR(r.objective, problem.evaluate(z.data(), nullptr, nullptr), 1e-12 * r.objective);
    return relativeGap(r.objective, reference);
  }
};

// MRPB's budget of 5 inner iterations; measured 0.063 against 0.57 (the start is 1.45 above).
TEST(NloptSolver, OneRoundOfTheDefaultComesCloseToTheReferenceWhereTheOldDidNot) {
  OneRound t;
  EXPECT_LT(t.gap(NloptDef{}, 5), 0.1);
  EXPECT_GT(t.gap(oldDefault(), 5), 0.3);
  EXPECT_LT(t.gap(NloptDef{}, 20), 0.02);  // 0.0084
}

// The planner's four rounds, measured by the objective_gap statistic: 0.038 against 0.60.
TEST(NloptSolver, TheFullSchemeEndsCloseToTheReferenceWhereTheOldDidNot) {
  for (const bool gauss_newton : {true, false}) {
    CorridorBand c;
    NloptSolver solver;
    solver.configure(gauss_newton ? NloptDef{} : oldDefault());
    ReferenceSolve reference;
    Band band = c.band;
    const OptimizeReport r = optimizeBand(band, c.cfg, c.inputs(), solver, &reference);
    ASSERT_TRUE(r.ok);
    ASSERT_TRUE(std::isfinite(r.objective_gap));
    EXPECT_GT(r.objective_gap, -1e-9);
    if (gauss_newton) {
      EXPECT_LT(r.objective_gap, 0.1);
    } else {
      EXPECT_GT(r.objective_gap, 0.3);
    }
  }
}

TEST(NloptSolver, KeepsTheRoundsEvaluationBudget) {
  OneRound t;
  for (const int run : {0, 1, 2, 5}) {
    for (const int inner : {1, 2, 3, 5, 20}) {
      NloptDef def;
      def.run_evaluations = run;
      std::vector<double> z;
      const SolveReport r = t.solve(def, inner, z);
      ASSERT_TRUE(r.ok) << "run " << run << " inner " << inner;
      EXPECT_LE(r.iterations, std::lround(def.evaluation_factor * inner))
          << "run " << run << " inner " << inner;
      EXPECT_LE(r.objective, t.problem.evaluate(t.z0.data(), nullptr, nullptr));
    }
  }
}

}  // namespace
}  // namespace mrpb::teb
