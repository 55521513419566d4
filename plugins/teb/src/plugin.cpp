// The TEB plugin: one band formulation, two inner solvers, exported as teb_ipopt and teb_nlopt.
#include <span>
#include <string>

#include "mrpb/planner.hpp"
#include "mrpb/teb/ipopt_solver.hpp"
#include "mrpb/teb/nlopt_solver.hpp"
#include "mrpb/teb/schema.hpp"
#include "mrpb/teb/teb_planner.hpp"

namespace mrpb::teb {
namespace {

struct IpoptTraits {
  static constexpr const char* kId = "teb_ipopt";
  static constexpr const char* kName = "TEB (Ipopt)";
  static constexpr const char* kSummary =
      "Timed elastic band (teb_local_planner, one band) solved by Ipopt with a banded "
      "Gauss-Newton Hessian.";
  struct Params : TebConfig {
    std::string linear_solver = "band_ldlt";
    std::string hessian = "gauss_newton";
    double damping = 1.0;
    int limited_memory_history = 6;
    double tol = 1e-4;
    std::string mu_strategy = "monotone";
    double mu_init = 1e-4;
    bool warm_start_init_point = true;
    double iteration_factor = 1.0;
  };
  using Solver = IpoptSolver;
  static const ParamSchema<Params>& schema() {
    using S = ParamSchema<Params>;
    static const ParamSchema<Params> s = tebSchema<Params>(
        S::choice("ipopt.linear_solver", &Params::linear_solver, {"band_ldlt", "mumps"},
                  "KKT solver: a pivot-free band LDL^T (fast for the band) or MUMPS."),
        S::choice("ipopt.hessian", &Params::hessian, {"gauss_newton", "limited_memory"},
                  "Hessian model: the Gauss-Newton sum of g2o's LM, or L-BFGS updates."),
        S::real("ipopt.damping", &Params::damping, 0.0, 1e6, "",
                "Levenberg-Marquardt lambda added to the Gauss-Newton Hessian diagonal."),
        S::integer("ipopt.limited_memory_history", &Params::limited_memory_history, 1, 100, "",
                   "History of the limited-memory Hessian."),
        S::real("ipopt.tol", &Params::tol, 1e-12, 1.0, "", "Ipopt's convergence tolerance."),
        S::choice("ipopt.mu_strategy", &Params::mu_strategy, {"monotone", "adaptive"},
                  "Barrier update: Fiacco-McCormick monotone (cheaper here) or adaptive."),
        S::real("ipopt.mu_init", &Params::mu_init, 1e-12, 10.0, "",
                "Initial barrier parameter (Ipopt's default is 0.1)."),
        S::flag("ipopt.warm_start_init_point", &Params::warm_start_init_point,
                "Start Ipopt as a warm start (smaller bound push, reused bound multipliers)."),
        S::real("ipopt.iteration_factor", &Params::iteration_factor, 0.1, 100.0, "",
                "Ipopt iterations per round = this times no_inner_iterations."));
    return s;
  }
  static void configure(Solver& solver, const Params& p) {
    const auto linear_solver =
        p.linear_solver == "mumps" ? IpoptLinearSolver::kMumps : IpoptLinearSolver::kBand;
    solver.configure({linear_solver, p.hessian == "limited_memory", p.damping,
                      p.limited_memory_history, p.tol, p.mu_strategy == "adaptive", p.mu_init,
                      p.warm_start_init_point, p.iteration_factor});
  }
};

struct NloptTraits {
  static constexpr const char* kId = "teb_nlopt";
  static constexpr const char* kName = "TEB (NLopt)";
  static constexpr const char* kSummary =
      "Timed elastic band (teb_local_planner, one band) solved by NLopt L-BFGS on TEB's soft "
      "objective.";
  struct Params : TebConfig {
    std::string algorithm = "lbfgs";
    double evaluation_factor = 3.0;
    double ftol_rel = 1e-5;
    int lbfgs_history = 6;
  };
  using Solver = NloptSolver;
  static const ParamSchema<Params>& schema() {
    using S = ParamSchema<Params>;
    static const ParamSchema<Params> s = tebSchema<Params>(
        S::choice("nlopt.algorithm", &Params::algorithm, {"lbfgs", "slsqp", "auglag"},
                  "NLopt algorithm: LD_LBFGS, LD_SLSQP, or AUGLAG around LD_LBFGS."),
        S::real("nlopt.evaluation_factor", &Params::evaluation_factor, 0.1, 1000.0, "",
                "Objective evaluations per round = this times no_inner_iterations."),
        S::real("nlopt.ftol_rel", &Params::ftol_rel, 0.0, 1.0, "",
                "Relative objective change that stops a round."),
        S::integer("nlopt.lbfgs_history", &Params::lbfgs_history, 1, 100, "",
                   "Stored gradient pairs of the quasi-Newton updates."));
    return s;
  }
  static void configure(Solver& solver, const Params& p) {
    const NloptAlgorithm a = p.algorithm == "slsqp"    ? NloptAlgorithm::kSlsqp
                             : p.algorithm == "auglag" ? NloptAlgorithm::kAuglag
                                                       : NloptAlgorithm::kLbfgs;
    solver.configure({a, p.evaluation_factor, p.ftol_rel, p.lbfgs_history});
  }
};

// The planner class the ABI helper wraps, for one solver.
template <class Traits>
class TebPlugin {
 public:
  static constexpr const char* kId = Traits::kId;
  static constexpr const char* kName = Traits::kName;
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kSummary = Traits::kSummary;
  using Params = typename Traits::Params;
  static const ParamSchema<Params>& schema() { return Traits::schema(); }

  TebPlugin(const mrpb_robot& robot, const Host&) : core_(robot) {}
  void reset(std::uint64_t) { core_.reset(); }
  void setGlobalPath(const mrpb_path_view& path) { core_.setGlobalPath(path); }
  mrpb_status plan(const mrpb_observation& obs, mrpb_command& cmd) {
    Traits::configure(solver_, params);
    core_.plan(params, solver_, obs, cmd);
    return MRPB_STATUS_OK;
  }
  std::span<const Stat> stats() const { return core_.stats(); }

  Params params;

 private:
  TebPlanner core_;
  typename Traits::Solver solver_;
};

}  // namespace
}  // namespace mrpb::teb

MRPB_PLANNER_PLUGIN(mrpb::teb::TebPlugin<mrpb::teb::IpoptTraits>,
                    mrpb::teb::TebPlugin<mrpb::teb::NloptTraits>)
