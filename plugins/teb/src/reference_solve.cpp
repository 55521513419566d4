#include "mrpb/teb/reference_solve.hpp"

namespace mrpb::teb {

ReferenceSolve::ReferenceSolve() {
  IpoptDef def;
  def.tol = 1e-10;
  solver_.configure(def);
}

SolveReport ReferenceSolve::solve(const Problem& problem, std::vector<double>& z) {
  constexpr int kMaxIterations = 3000;  // max_iter = iteration_factor (1) x this
  return solver_.solve(problem, z, kMaxIterations);
}

double relativeGap(double f, double reference) { return (f - reference) / reference; }

}  // namespace mrpb::teb
