// Ipopt with the band solver registered as MA27, against Ipopt with MUMPS, on small NLPs whose
// KKT matrices are indefinite (an equality constraint) or need inertia correction (a non-convex
// objective): the two solvers must agree on the optimum.
#include "mrpb/teb/ipopt_band_solver.hpp"

#include <gtest/gtest.h>
#include <coin/IpIpoptApplication.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "small_nlps.hpp"

namespace mrpb::teb {
namespace {

using testing::ConstrainedSphere;
using testing::DoubleWell;

template <class Nlp>
std::vector<double> solveWith(const std::string& linear_solver) {
  registerIpoptBandSolver();
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("linear_solver", linear_solver);
  app->Options()->SetStringValue("linear_system_scaling", "none");
  std::istringstream no_option_file;
  EXPECT_EQ(app->Initialize(no_option_file), Ipopt::Solve_Succeeded);
  Ipopt::SmartPtr<Nlp> nlp = new Nlp();
  EXPECT_EQ(app->OptimizeTNLP(nlp), Ipopt::Solve_Succeeded) << linear_solver;
  return nlp->x;
}

TEST(IpoptBandSolver, SolvesAnEqualityConstrainedProblemAsMumpsDoes) {
  const std::vector<double> band = solveWith<ConstrainedSphere>("ma27");
  const std::vector<double> mumps = solveWith<ConstrainedSphere>("mumps");
  ASSERT_EQ(band.size(), 4u);
  // The optimum is x_i = i - 5/4 (the multiplier spreads the excess sum 6 - 1 evenly).
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(band[i], i - 1.25, 1e-6);
    EXPECT_NEAR(band[i], mumps[i], 1e-8);
  }
}

TEST(IpoptBandSolver, CorrectsTheInertiaOfANonConvexProblemAsMumpsDoes) {
  const std::vector<double> band = solveWith<DoubleWell>("ma27");
  const std::vector<double> mumps = solveWith<DoubleWell>("mumps");
  ASSERT_EQ(band.size(), 1u);
  EXPECT_NEAR(4.0 * band[0] * (band[0] * band[0] - 1.0) + 0.1, 0.0, 1e-6);
  EXPECT_GT(12.0 * band[0] * band[0] - 4.0, 0.0);  // a minimum, not the maximum near 0
  EXPECT_NEAR(band[0], mumps[0], 1e-8);
}

}  // namespace
}  // namespace mrpb::teb
