// NLopt on the band problem, all on the same soft objective with the interval bounds: L-BFGS
// (the faithful choice), SLSQP (dense quasi-Newton), or AUGLAG around a local L-BFGS.
#pragma once

#include "mrpb/teb/solver.hpp"

namespace mrpb::teb {

enum class NloptAlgorithm { kLbfgs, kSlsqp, kAuglag };

struct NloptDef {
  NloptAlgorithm algorithm = NloptAlgorithm::kLbfgs;
  double evaluation_factor = 3.0;  // maxeval = evaluation_factor * no_inner_iterations
  double ftol_rel = 1e-5;
  int lbfgs_history = 6;
};

class NloptSolver final : public Solver {
 public:
  void configure(const NloptDef& def) { def_ = def; }
  SolveReport solve(const Problem& problem, std::vector<double>& z, int max_iterations) override;

 private:
  NloptDef def_;
};

}  // namespace mrpb::teb
