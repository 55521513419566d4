// NLopt on the band problem. By default (gauss_newton) NLopt's algorithm runs in the variables of
// a WhitenedProblem, in short runs between which our code moves the origin to the best point,
// computes a new damped Gauss-Newton metric there and adapts the damping from the run's gain
// ratio, as Levenberg-Marquardt does (docs/planners/teb.md, "teb_nlopt's solver"). Without it,
// NLopt works on the band's own variables with the interval bounds.
#pragma once

#include <vector>

#include "mrpb/teb/solver.hpp"
#include "mrpb/teb/whitened_problem.hpp"

namespace mrpb::teb {

enum class NloptAlgorithm {
  kLbfgs,
  kSlsqp,
  kAuglag,  // around a local LD_LBFGS
  kTnewton,
  kTnewtonPrecondRestart,
  kMma,
  kCcsaq,
  kVar2,  // the last: nlopt_solver.cpp maps them by position
};

struct NloptDef {
  NloptAlgorithm algorithm = NloptAlgorithm::kLbfgs;
  bool gauss_newton = true;
  // Problem evaluations per round = evaluation_factor * no_inner_iterations (with gauss_newton,
  // one per metric included); without gauss_newton NLopt's maxeval, which it may overrun within
  // a line search.
  double evaluation_factor = 2.0;
  double ftol_rel = 1e-5;
  int lbfgs_history = 6;
  double damping = 10.0;  // gauss_newton: lambda of each round's first metric
  // gauss_newton: Problem evaluations of each NLopt run, which starts at a fresh metric's origin
  // (0: one metric and one run per round).
  int run_evaluations = 2;
};

class NloptSolver final : public Solver {
 public:
  void configure(const NloptDef& def) { def_ = def; }
  SolveReport solve(const Problem& problem, std::vector<double>& z, int max_iterations) override;

 private:
  SolveReport solveDirect(const Problem& problem, std::vector<double>& z, int max_eval) const;
  SolveReport solveWhitened(const Problem& problem, std::vector<double>& z, int max_eval);

  NloptDef def_;
  WhitenedProblem whitened_;  // kept for its buffers
  std::vector<double> y_;
};

}  // namespace mrpb::teb
