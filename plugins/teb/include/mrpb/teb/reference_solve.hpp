// The yardstick of the inner solvers' convergence: one round's problem solved to a tight
// tolerance, against which the objective a solver reached is measured (the planners' stat
// objective_gap, and the TebSolver benchmark).
#pragma once

#include <vector>

#include "mrpb/teb/ipopt_solver.hpp"
#include "mrpb/teb/problem.hpp"

namespace mrpb::teb {

class ReferenceSolve {
 public:
  ReferenceSolve();
  // Ipopt with the Gauss-Newton Hessian, tol 1e-10 and up to 3000 iterations from z, the
  // round's start, in place. A problem with several local minima may let another solver end
  // lower: gaps against it can be negative.
  SolveReport solve(const Problem& problem, std::vector<double>& z);

 private:
  IpoptSolver solver_;
};

// (f - reference) / reference; the band objective is positive (the time-optimal term alone is).
double relativeGap(double f, double reference);

}  // namespace mrpb::teb
