// Ipopt (interior point) on the band problem with the banded Gauss-Newton Hessian or a
// limited-memory approximation, its linear systems solved by the band LDL^T (ipopt_band_solver.hpp)
// or by MUMPS. MUMPS solves are serialised process-wide: MUMPS is not re-entrant.
#pragma once

#include <memory>

#include "mrpb/teb/solver.hpp"

namespace mrpb::teb {

enum class IpoptLinearSolver {
  kBand,   // factorBandLdlt, registered as Ipopt's MA27
  kMumps,  // the MUMPS Debian's Ipopt is built with
};

struct IpoptDef {
  IpoptLinearSolver linear_solver = IpoptLinearSolver::kBand;
  bool limited_memory = false;  // hessian_approximation limited-memory instead of Gauss-Newton
  double damping = 1.0;         // lambda added to the Gauss-Newton diagonal (LM damping)
  int limited_memory_history = 6;
  double tol = 1e-4;
  bool adaptive_mu = false;  // mu_strategy adaptive (Ipopt's quality-function oracle) or monotone
  // Initial barrier parameter. The only bound (dt >= dt_min) is almost never active, so a large
  // mu only distorts the objective (-mu log(dt - dt_min) slows the band) for the few iterations
  // a round has.
  double mu_init = 1e-4;
  bool warm_start_init_point = true;
  double iteration_factor = 1.0;  // max_iter = iteration_factor * no_inner_iterations
  bool operator==(const IpoptDef&) const = default;
};

class IpoptSolver final : public Solver {
 public:
  IpoptSolver();
  ~IpoptSolver() override;
  void configure(const IpoptDef& def) { def_ = def; }
  SolveReport solve(const Problem& problem, std::vector<double>& z, int max_iterations) override;

 private:
  // Sets Ipopt's options from def_ and max_iter, unless they are those of the last solve:
  // every option set is a lookup by name.
  void applyOptions(int max_iter);

  struct App;
  std::unique_ptr<App> app_;
  IpoptDef def_;
};

}  // namespace mrpb::teb
