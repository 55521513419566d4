// The TEB plugin: one band formulation, two inner solvers, exported as teb_ipopt and teb_nlopt.
#include <span>
#include <string>
#include <utility>
#include <vector>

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
      "objective, in variables whitened by a damped Gauss-Newton metric.";
  static constexpr std::pair<const char*, NloptAlgorithm> kAlgorithms[] = {
      {"lbfgs", NloptAlgorithm::kLbfgs},
      {"slsqp", NloptAlgorithm::kSlsqp},
      {"auglag", NloptAlgorithm::kAuglag},
      {"tnewton", NloptAlgorithm::kTnewton},
      {"tnewton_precond_restart", NloptAlgorithm::kTnewtonPrecondRestart},
      {"mma", NloptAlgorithm::kMma},
      {"ccsaq", NloptAlgorithm::kCcsaq},
      {"var2", NloptAlgorithm::kVar2}};
  static const char* nameOf(NloptAlgorithm a) {
    for (const auto& [name, value] : kAlgorithms)
      if (value == a) return name;
    return kAlgorithms[0].first;
  }
  static NloptAlgorithm algorithmNamed(const std::string& name) {
    for (const auto& [key, value] : kAlgorithms)
      if (name == key) return value;
    return kAlgorithms[0].second;
  }
  static std::vector<const char*> algorithmNames() {
    std::vector<const char*> out;
    for (const auto& entry : kAlgorithms) out.push_back(entry.first);
    return out;
  }
  // The defaults are NloptDef's, which the solver benchmark and the tests use as well.
  struct Params : TebConfig {
    std::string algorithm = nameOf(NloptDef{}.algorithm);
    bool gauss_newton = NloptDef{}.gauss_newton;
    double evaluation_factor = NloptDef{}.evaluation_factor;
    double ftol_rel = NloptDef{}.ftol_rel;
    int lbfgs_history = NloptDef{}.lbfgs_history;
    double damping = NloptDef{}.damping;
    int run_evaluations = NloptDef{}.run_evaluations;
  };
  using Solver = NloptSolver;
  static const ParamSchema<Params>& schema() {
    using S = ParamSchema<Params>;
    static const ParamSchema<Params> s = tebSchema<Params>(
        S::choice("nlopt.algorithm", &Params::algorithm, algorithmNames(),
                  "NLopt algorithm: LD_LBFGS, LD_SLSQP, AUGLAG around LD_LBFGS, LD_TNEWTON, "
                  "LD_TNEWTON_PRECOND_RESTART, LD_MMA, LD_CCSAQ, LD_VAR2."),
        S::flag("nlopt.gauss_newton", &Params::gauss_newton,
                "Run NLopt in variables whitened by a damped Gauss-Newton metric, renewed after "
                "every nlopt.run_evaluations with Levenberg-Marquardt damping control; "
                "off: on the band's variables."),
        S::real("nlopt.evaluation_factor", &Params::evaluation_factor, 0.1, 1000.0, "",
                "Objective evaluations per round = this times no_inner_iterations."),
        S::real("nlopt.ftol_rel", &Params::ftol_rel, 0.0, 1.0, "",
                "Relative objective change that stops a round."),
        S::integer("nlopt.lbfgs_history", &Params::lbfgs_history, 1, 100, "",
                   "Stored gradient pairs of the quasi-Newton updates."),
        S::real("nlopt.damping", &Params::damping, 1e-3, 1e6, "",
                "nlopt.gauss_newton: Levenberg-Marquardt lambda of each round's first metric."),
        S::integer("nlopt.run_evaluations", &Params::run_evaluations, 0, 1000, "",
                   "nlopt.gauss_newton: objective evaluations of each NLopt run, from the "
                   "origin of a fresh metric (0: one metric and one run per round)."));
    return s;
  }
  static void configure(Solver& solver, const Params& p) {
    solver.configure({algorithmNamed(p.algorithm), p.gauss_newton, p.evaluation_factor, p.ftol_rel,
                      p.lbfgs_history, p.damping, p.run_evaluations});
  }
};

// The planner class the ABI helper wraps, for one solver.
template <class Traits>
class TebPlugin {
 public:
  static constexpr const char* kId = Traits::kId;
  // The band avoids costmap obstacles and the moving obstacles, starting from the global path;
  // deterministic.
  static constexpr const char* kFeatures[] = {MRPB_FEATURE_USES_COSTMAP,
                                              MRPB_FEATURE_USES_GLOBAL_PATH,
                                              MRPB_FEATURE_TRACKS_PEDESTRIANS, nullptr};
  static constexpr const char* kName = Traits::kName;
  static constexpr const char* kVersion = "1.0.0";
  static constexpr const char* kSummary = Traits::kSummary;
  using Params = typename Traits::Params;
  static const ParamSchema<Params>& schema() { return Traits::schema(); }

  TebPlugin(const mrpb_robot& robot, const Host&) : core_(robot) {
    core_.collectGeometry(&geometry_);
  }
  void reset(std::uint64_t) { core_.reset(); }
  void setGlobalPath(const mrpb_path_view& path) { core_.setGlobalPath(path); }
  mrpb_status plan(const mrpb_observation& obs, mrpb_command& cmd) {
    Traits::configure(solver_, params);
    core_.plan(params, solver_, obs, cmd);
    return MRPB_STATUS_OK;
  }
  std::span<const Stat> stats() const { return core_.stats(); }
  DebugGeometry& debugGeometry() { return geometry_; }

  Params params;

 private:
  DebugGeometry geometry_;
  TebPlanner core_;
  typename Traits::Solver solver_;
};

}  // namespace
}  // namespace mrpb::teb

MRPB_PLANNER_PLUGIN(mrpb::teb::TebPlugin<mrpb::teb::IpoptTraits>,
                    mrpb::teb::TebPlugin<mrpb::teb::NloptTraits>)
