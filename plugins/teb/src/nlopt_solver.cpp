#include "mrpb/teb/nlopt_solver.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrpb::teb {

namespace {

struct Objective {
  const Problem* problem;
  int evaluations = 0;
};

double objective(unsigned n, const double* z, double* grad, void* data) {
  auto* o = static_cast<Objective*>(data);
  ++o->evaluations;
  (void)n;
  return o->problem->evaluate(z, grad, nullptr);
}

nlopt::algorithm algorithmOf(NloptAlgorithm a) {
  switch (a) {
    case NloptAlgorithm::kSlsqp:
      return nlopt::LD_SLSQP;
    case NloptAlgorithm::kAuglag:
      return nlopt::AUGLAG;
    case NloptAlgorithm::kLbfgs:
      break;
  }
  return nlopt::LD_LBFGS;
}

}  // namespace

SolveReport NloptSolver::solve(const Problem& problem, std::vector<double>& z, int max_iterations) {
  const unsigned n = static_cast<unsigned>(z.size());
  const int max_eval =
      std::max(1, static_cast<int>(std::lround(def_.evaluation_factor * max_iterations)));
  nlopt::opt opt(algorithmOf(def_.algorithm), n);
  opt.set_lower_bounds(problem.lowerBounds());
  opt.set_maxeval(max_eval);
  opt.set_ftol_rel(def_.ftol_rel);
  opt.set_vector_storage(static_cast<unsigned>(def_.lbfgs_history));
  if (def_.algorithm == NloptAlgorithm::kAuglag) {
    // The subsidiary optimiser needs its own stopping rules; the outer budget still applies.
    nlopt::opt local(nlopt::LD_LBFGS, n);
    local.set_ftol_rel(def_.ftol_rel);
    local.set_maxeval(max_eval);
    local.set_vector_storage(static_cast<unsigned>(def_.lbfgs_history));
    opt.set_local_optimizer(local);
  }
  Objective data{&problem};
  opt.set_min_objective(objective, &data);

  SolveReport r;
  double f = 0.0;
  try {
    r.status = static_cast<int>(opt.optimize(z, f));
    r.ok = true;
  } catch (const nlopt::roundoff_limited&) {
    // z holds the best point found so far, as NLopt documents for this case.
    r.status = static_cast<int>(nlopt::ROUNDOFF_LIMITED);
    r.ok = true;
    f = problem.evaluate(z.data(), nullptr, nullptr);
  } catch (const std::exception&) {
    r.status = static_cast<int>(nlopt::FAILURE);
    r.ok = false;
  }
  r.ok = r.ok && std::isfinite(f) &&
         std::all_of(z.begin(), z.end(), [](double v) { return std::isfinite(v); });
  r.objective = f;
  r.iterations = data.evaluations;
  return r;
}

}  // namespace mrpb::teb
