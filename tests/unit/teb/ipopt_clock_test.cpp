// Ipopt 3.11's step clocks are off wherever the TEB solver is linked (ipopt_solver.cpp): libipopt
// must bind to its definitions, so a solve that burns CPU reports neither CPU nor wall time.
// (This binary links the solver through the optimizer tests.)
#include <gtest/gtest.h>
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>

#include <chrono>
#include <sstream>

#include "small_nlps.hpp"

namespace mrpb::teb {
namespace {

TEST(IpoptStepClocks, ReadZeroSoASolveThatBurnsCpuReportsNone) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", 0);
  std::istringstream no_option_file;
  ASSERT_EQ(app->Initialize(no_option_file), Ipopt::Solve_Succeeded);
  Ipopt::SmartPtr<testing::DoubleWell> nlp = new testing::DoubleWell();
  nlp->busy_seconds = 0.05;
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(app->OptimizeTNLP(nlp), Ipopt::Solve_Succeeded);
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  EXPECT_GT(took.count(), 0.04);  // the burn happened
  EXPECT_EQ(app->Statistics()->TotalCpuTime(), 0.0);
  EXPECT_EQ(app->Statistics()->TotalSysTime(), 0.0);
  EXPECT_EQ(app->Statistics()->TotalWallclockTime(), 0.0);
}

}  // namespace
}  // namespace mrpb::teb
