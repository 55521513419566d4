// TEB's optimizeTEB: no_outer_iterations rounds of {autoResize, build the edges (re-associating
// obstacles), no_inner_iterations of the inner solver}, doubling (weight_adapt_factor) the
// obstacle weight multiplier after each round.
#pragma once

#include <cmath>

#include "mrpb/teb/band.hpp"
#include "mrpb/teb/config.hpp"
#include "mrpb/teb/problem.hpp"
#include "mrpb/teb/reference_solve.hpp"
#include "mrpb/teb/solver.hpp"

namespace mrpb::teb {

struct OptimizeReport {
  bool ok = false;
  int status = 0;          // the inner solver's code of the last round
  int iterations = 0;      // summed over rounds
  double objective = 0;    // f after the last round, with its weights
  int obstacle_edges = 0;  // of the last round
  // relativeGap(objective, the reference's objective on the last round's problem from that
  // round's start); NaN without a reference or when its solve failed.
  double objective_gap = std::nan("");
};

// Optimises `band` (at least 3 poses) in place. On a failed round the band is left as it was
// before that round and the report says !ok. With a `reference`, the last round's problem is
// solved again by it, which is what objective_gap is measured against.
OptimizeReport optimizeBand(Band& band, const TebConfig& cfg, const ProblemInputs& in,
                            Solver& solver, ReferenceSolve* reference = nullptr);

}  // namespace mrpb::teb
