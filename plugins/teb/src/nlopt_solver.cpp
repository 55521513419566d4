#include "mrpb/teb/nlopt_solver.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>

namespace mrpb::teb {

namespace {

nlopt_algorithm algorithmOf(NloptAlgorithm a) {
  constexpr nlopt_algorithm kInEnumOrder[] = {NLOPT_LD_LBFGS,
                                              NLOPT_LD_SLSQP,
                                              NLOPT_AUGLAG,
                                              NLOPT_LD_TNEWTON,
                                              NLOPT_LD_TNEWTON_PRECOND_RESTART,
                                              NLOPT_LD_MMA,
                                              NLOPT_LD_CCSAQ,
                                              NLOPT_LD_VAR2};
  static_assert(std::size(kInEnumOrder) == static_cast<std::size_t>(NloptAlgorithm::kVar2) + 1);
  return kInEnumOrder[static_cast<std::size_t>(a)];
}

using Optimizer = std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)>;

Optimizer makeOptimizer(const NloptDef& def, unsigned n, int max_eval) {
  Optimizer opt(nlopt_create(algorithmOf(def.algorithm), n), nlopt_destroy);
  nlopt_set_maxeval(opt.get(), max_eval);
  nlopt_set_ftol_rel(opt.get(), def.ftol_rel);
  nlopt_set_vector_storage(opt.get(), static_cast<unsigned>(def.lbfgs_history));
  if (def.algorithm == NloptAlgorithm::kAuglag) {
    // The subsidiary optimiser needs its own stopping rules; the outer budget still applies.
    const Optimizer local(nlopt_create(NLOPT_LD_LBFGS, n), nlopt_destroy);
    nlopt_set_ftol_rel(local.get(), def.ftol_rel);
    nlopt_set_maxeval(local.get(), max_eval);
    nlopt_set_vector_storage(local.get(), static_cast<unsigned>(def.lbfgs_history));
    nlopt_set_local_optimizer(opt.get(), local.get());  // copies it
  }
  return opt;
}

struct Direct {
  const Problem* problem;
  int evaluations = 0;

  static double objective(unsigned, const double* z, double* grad, void* data) {
    auto* o = static_cast<Direct*>(data);
    ++o->evaluations;
    return o->problem->evaluate(z, grad, nullptr);
  }
};

// NLopt checks maxeval between line searches only, and one line search can take many
// evaluations: the round's budget is kept here, by stopping NLopt once it is spent.
struct Budgeted {
  WhitenedProblem* whitened;
  nlopt_opt opt;
  int budget;  // Problem evaluations left to the current run, its metric's included

  static double objective(unsigned n, const double* y, double* grad, void* data) {
    auto* o = static_cast<Budgeted*>(data);
    const bool origin = std::all_of(y, y + n, [](double v) { return v == 0.0; });
    if (!origin && o->whitened->evaluations() >= o->budget) {
      nlopt_force_stop(o->opt);
      return HUGE_VAL;  // never kept: the best point is the WhitenedProblem's
    }
    return o->whitened->evaluate(y, grad);
  }
};

// Levenberg-Marquardt's damping update from the gain ratio of its step, NLopt's first trial
// (Madsen, Nielsen and Tingleff's rule of thumb): trust the model more after a good step, much
// less after one that did not pay. The gain of the run's best point would not do: NLopt's line
// search cuts a bad step back until the model fits it, and that gain says nothing of the step.
double nextDamping(double lambda, double gain) {
  constexpr double kMin = 1e-3, kMax = 1e6;
  if (std::isnan(gain)) return lambda;
  if (gain > 0.75) return std::max(lambda / 3.0, kMin);
  if (gain < 0.0) return std::min(lambda * 8.0, kMax);
  if (gain < 0.25) return std::min(lambda * 2.0, kMax);
  return lambda;
}

}  // namespace

SolveReport NloptSolver::solve(const Problem& problem, std::vector<double>& z, int max_iterations) {
  const int max_eval =
      std::max(1, static_cast<int>(std::lround(def_.evaluation_factor * max_iterations)));
  SolveReport r =
      def_.gauss_newton ? solveWhitened(problem, z, max_eval) : solveDirect(problem, z, max_eval);
  r.ok = r.ok && std::isfinite(r.objective) &&
         std::all_of(z.begin(), z.end(), [](double v) { return std::isfinite(v); });
  return r;
}

SolveReport NloptSolver::solveDirect(const Problem& problem, std::vector<double>& z,
                                     int max_eval) const {
  const Optimizer opt = makeOptimizer(def_, static_cast<unsigned>(z.size()), max_eval);
  Direct data{&problem};
  nlopt_set_lower_bounds(opt.get(), problem.lowerBounds().data());
  nlopt_set_min_objective(opt.get(), Direct::objective, &data);
  SolveReport r;
  r.status = nlopt_optimize(opt.get(), z.data(), &r.objective);
  // At NLOPT_ROUNDOFF_LIMITED z holds the best point found, but the objective is not set.
  if (r.status == NLOPT_ROUNDOFF_LIMITED)
    r.objective = problem.evaluate(z.data(), nullptr, nullptr);
  r.ok = r.status > 0 || r.status == NLOPT_ROUNDOFF_LIMITED;
  r.iterations = data.evaluations;
  return r;
}

// Runs of run_evaluations NLopt evaluations, each from the origin of a fresh metric: a unit
// step there is the Levenberg-Marquardt step, which NLopt's line search cuts back or extends and
// its quasi-Newton update corrects. Between runs our code moves the origin to the run's best
// point and adapts lambda to how well the model predicted that step. The round ends when its
// budget is spent or NLopt stops a run by its own criteria.
SolveReport NloptSolver::solveWhitened(const Problem& problem, std::vector<double>& z,
                                       int max_eval) {
  const unsigned n = static_cast<unsigned>(z.size());
  // NLopt's first call of a run, at the origin, is answered by the metric's evaluation.
  const int per_run = def_.run_evaluations > 0 ? def_.run_evaluations + 1 : 0;
  const Optimizer opt = makeOptimizer(def_, n, per_run);
  Budgeted data{&whitened_, opt.get(), 0};
  nlopt_set_min_objective(opt.get(), Budgeted::objective, &data);
  SolveReport r;
  double lambda = def_.damping;
  int spent = 0;
  for (;;) {
    if (!whitened_.reset(problem, z.data(), lambda)) return r;
    data.budget = max_eval - spent;
    y_.assign(n, 0.0);
    double f = 0.0;
    r.status = nlopt_optimize(opt.get(), y_.data(), &f);
    const double gain = whitened_.firstStepGain();
    whitened_.recenter();
    whitened_.point(nullptr, z.data());
    spent += whitened_.evaluations();
    if (r.status == NLOPT_INVALID_ARGS || r.status == NLOPT_OUT_OF_MEMORY) return r;
    // A new metric needs room for a step after its own evaluation.
    const bool spent_all = max_eval - spent < 2;
    if (spent_all) r.status = NLOPT_MAXEVAL_REACHED;  // also when we stopped it
    if (spent_all || r.status != NLOPT_MAXEVAL_REACHED) break;
    lambda = nextDamping(lambda, gain);
  }
  r.ok = true;
  r.objective = whitened_.originValue();
  r.iterations = spent;
  return r;
}

}  // namespace mrpb::teb
