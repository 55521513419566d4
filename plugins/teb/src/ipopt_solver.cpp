#include "mrpb/teb/ipopt_solver.hpp"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>
#include <coin/IpUtils.hpp>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>
#include <sstream>

#include "mrpb/teb/ipopt_band_solver.hpp"

// Ipopt 3.11 times every step of every iteration (TimedTask::Start/End), each time asking the
// kernel for the process' user and system time (getrusage) and the wall clock. The times only
// feed Ipopt's timing statistics and its max_cpu_time limit, which the planner uses neither of;
// but on a virtual machine each getrusage is a slow exit to the hypervisor, and they were ~40 % of
// teb_ipopt's plan() here, the wall clock another ~1.5 % (perf, docs/planners/teb.md). Ipopt 3.12
// made the timing optional and 3.14 turned it off by default; for 3.11 these definitions,
// exported, take the place of libipopt's own (its calls go through the PLT, and this library comes
// before it in their lookup scope), so every process with this solver runs Ipopt untimed.
namespace Ipopt {
__attribute__((visibility("default"))) Number CpuTime() { return 0.0; }
__attribute__((visibility("default"))) Number SysTime() { return 0.0; }
__attribute__((visibility("default"))) Number WallclockTime() { return 0.0; }
}  // namespace Ipopt

namespace mrpb::teb {

namespace {

// MUMPS keeps global state: one solve at a time in the process.
std::mutex& ipoptMutex() {
  static std::mutex m;
  return m;
}

// The band problem of one round as an Ipopt TNLP. One object is kept per solver and re-bound to
// each round's problem, so that Ipopt can re-optimise (reusing MUMPS' analysis) while the
// structure stays the same.
class BandTnlp final : public Ipopt::TNLP {
 public:
  // exact_hessian false: Ipopt approximates the Hessian (limited memory) and never asks for it.
  void bind(const Problem& problem, std::vector<double>& z, double damping, bool exact_hessian) {
    problem_ = &problem;
    z_ = &z;
    damping_ = damping;
    exact_hessian_ = exact_hessian;
    lower_ = problem.lowerBounds();
    grad_.resize(z.size());
    hessian_band_.resize(z.size() * (Problem::kBandwidth + 1));
    x_.resize(z.size());
    value_current_ = false;
    derivatives_current_ = false;
    objective_ = 0.0;
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = static_cast<Ipopt::Index>(z_->size());
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = problem_->hessianNonZeros();
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index,
                       Ipopt::Number*, Ipopt::Number*) override {
    constexpr double kInfinity = 1e19;  // Ipopt's nlp_lower/upper_bound_inf default
    for (Ipopt::Index k = 0; k < n; ++k) {
      x_l[k] = std::isfinite(lower_[k]) ? lower_[k] : -kInfinity;
      x_u[k] = kInfinity;
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index, bool,
                          Ipopt::Number*) override {
    if (init_x) std::copy(z_->begin(), z_->end(), x);
    if (init_z) {
      const bool reuse = static_cast<Ipopt::Index>(z_lower_.size()) == n;
      for (Ipopt::Index k = 0; k < n; ++k) {
        z_L[k] = reuse ? z_lower_[k] : 0.0;
        z_U[k] = 0.0;
      }
    }
    return true;  // m = 0: there are no constraint multipliers to set
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override {
    if (!atEvaluatedPoint(x)) {
      value_ = problem_->evaluate(x, nullptr, nullptr);
      std::copy(x, x + x_.size(), x_.begin());
      value_current_ = true;
      derivatives_current_ = false;
    }
    obj_value = value_;
    return std::isfinite(obj_value);
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) override {
    updateDerivatives(x);
    std::copy(grad_.begin(), grad_.end(), grad_f);
    return std::all_of(grad_f, grad_f + n, [](double g) { return std::isfinite(g); });
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Number*) override {
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index*, Ipopt::Index*, Ipopt::Number*) override {
    return true;
  }

  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number*, bool, Ipopt::Index nele_hess, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (values == nullptr) {
      problem_->hessianStructure(iRow, jCol);
      return true;
    }
    updateDerivatives(x);
    problem_->packHessian(hessian_band_.data(), values);
    for (Ipopt::Index k = 0; k < nele_hess; ++k) values[k] *= obj_factor;
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    z_->assign(x, x + n);
    z_lower_.assign(z_L, z_L + n);
    objective_ = obj_value;
  }

  double objective() const { return objective_; }

 private:
  // Whether the last evaluation was at x. Ipopt's new_x only compares x with its own previous
  // call; but its gradient scaling evaluates the starting point through another vector before
  // the algorithm evaluates it again, and comparing the values makes that a single evaluation.
  bool atEvaluatedPoint(const double* x) const {
    return value_current_ && std::equal(x_.begin(), x_.end(), x);
  }

  // Ipopt asks for the gradient and then the Hessian at each accepted point: one pass computes
  // both, and the value with them.
  void updateDerivatives(const double* x) {
    if (derivatives_current_ && atEvaluatedPoint(x)) return;
    double* const hessian = exact_hessian_ ? hessian_band_.data() : nullptr;
    value_ = problem_->evaluate(x, grad_.data(), hessian);
    std::copy(x, x + x_.size(), x_.begin());
    value_current_ = true;
    derivatives_current_ = true;
    if (hessian == nullptr) return;
    // Levenberg-Marquardt damping, as g2o adds lambda I: the Gauss-Newton model is singular
    // along directions where every penalty sits in its dead zone.
    for (std::size_t r = 0; r < grad_.size(); ++r)
      hessian[r * (Problem::kBandwidth + 1)] += damping_;
  }

  const Problem* problem_ = nullptr;
  std::vector<double>* z_ = nullptr;
  double damping_ = 0.0;
  bool exact_hessian_ = true;
  std::vector<double> z_lower_;  // bound multipliers of the last solve, for warm starts
  std::vector<double> lower_;
  std::vector<double> grad_;
  std::vector<double> hessian_band_;
  std::vector<double> x_;             // the point of the last evaluation
  double value_ = 0.0;                // f at x_
  bool value_current_ = false;        // false until this round's first evaluation
  bool derivatives_current_ = false;  // grad_ and hessian_band_ are at x_ too
  double objective_ = 0.0;
};

bool usable(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
    case Ipopt::Search_Direction_Becomes_Too_Small:
    case Ipopt::Feasible_Point_Found:
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded:
      return true;
    default:
      return false;
  }
}

// What Ipopt set up in its last solve; re-optimising needs all of it unchanged.
struct SetUp {
  int n = -1;  // -1: nothing set up yet
  bool limited_memory = false;
  IpoptLinearSolver linear_solver = IpoptLinearSolver::kBand;
  bool operator==(const SetUp&) const = default;
};

}  // namespace

struct IpoptSolver::App {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::SmartPtr<BandTnlp> tnlp = new BandTnlp();
  SetUp solved;
  std::optional<IpoptDef> applied;  // the options of the last solve
  int applied_max_iter = 0;
};

IpoptSolver::IpoptSolver() : app_(std::make_unique<App>()) {
  Ipopt::OptionsList& o = *app_->app->Options();
  o.SetStringValue("sb", "yes");
  o.SetIntegerValue("print_level", 0);
  // The KKT matrix is the damped Gauss-Newton Hessian plus the barrier diagonal: positive
  // definite and well scaled, so neither solver gains from pre-scaling it.
  o.SetStringValue("linear_system_scaling", "none");
  // For bands of ~100 variables MUMPS' per-call overhead dominates; pre-scaling and a large
  // workspace only add to it (profiled: see docs/planners/teb.md).
  o.SetIntegerValue("mumps_permuting_scaling", 0);
  o.SetIntegerValue("mumps_scaling", 0);
  o.SetIntegerValue("mumps_mem_percent", 5);
  // With m = 0 there is no constraint violation for second-order corrections to reduce, and the
  // damped Gauss-Newton KKT matrix is positive definite, so a direct solve needs no iterative
  // refinement: both only added MUMPS calls (measured: 17 -> 13 ms CPU per plan()).
  o.SetIntegerValue("max_soc", 0);
  o.SetIntegerValue("min_refinement_steps", 0);
  // The band solver asks for exactly the workspace it uses; Ipopt's default of five times that
  // for HSL's MA27 put each solve's arrays past malloc's mmap threshold (page faults, munmap).
  o.SetNumericValue("ma27_la_init_factor", 1.0);
  o.SetNumericValue("ma27_liw_init_factor", 1.0);
  std::istringstream no_option_file;  // never read an ipopt.opt from the working directory
  app_->app->Initialize(no_option_file);
}

IpoptSolver::~IpoptSolver() = default;

void IpoptSolver::applyOptions(int max_iter) {
  if (app_->applied && *app_->applied == def_ && app_->applied_max_iter == max_iter) return;
  Ipopt::OptionsList& o = *app_->app->Options();
  o.SetIntegerValue("max_iter", max_iter);
  o.SetNumericValue("tol", def_.tol);
  o.SetStringValue("mu_strategy", def_.adaptive_mu ? "adaptive" : "monotone");
  o.SetNumericValue("mu_init", def_.mu_init);
  o.SetStringValue("hessian_approximation", def_.limited_memory ? "limited-memory" : "exact");
  o.SetIntegerValue("limited_memory_max_history", def_.limited_memory_history);
  o.SetStringValue("warm_start_init_point", def_.warm_start_init_point ? "yes" : "no");
  const bool band = def_.linear_solver == IpoptLinearSolver::kBand;
  if (band) registerIpoptBandSolver();
  o.SetStringValue("linear_solver", band ? "ma27" : "mumps");
  app_->applied = def_;
  app_->applied_max_iter = max_iter;
}

SolveReport IpoptSolver::solve(const Problem& problem, std::vector<double>& z, int max_iterations) {
  applyOptions(std::max(1, static_cast<int>(std::lround(def_.iteration_factor * max_iterations))));
  const bool band = def_.linear_solver == IpoptLinearSolver::kBand;
  BandTnlp& tnlp = *app_->tnlp;
  tnlp.bind(problem, z, def_.damping, !def_.limited_memory);
  const SetUp setup{static_cast<int>(z.size()), def_.limited_memory, def_.linear_solver};
  Ipopt::ApplicationReturnStatus status;
  {
    std::unique_lock<std::mutex> lock(ipoptMutex(), std::defer_lock);
    if (!band) lock.lock();
    status = setup == app_->solved ? app_->app->ReOptimizeTNLP(app_->tnlp)
                                   : app_->app->OptimizeTNLP(app_->tnlp);
  }
  app_->solved = setup;
  SolveReport r;
  r.status = static_cast<int>(status);
  r.ok =
      usable(status) && std::all_of(z.begin(), z.end(), [](double v) { return std::isfinite(v); });
  r.objective = tnlp.objective();
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app_->app->Statistics();
  r.iterations = Ipopt::IsValid(stats) ? stats->IterationCount() : 0;
  return r;
}

}  // namespace mrpb::teb
