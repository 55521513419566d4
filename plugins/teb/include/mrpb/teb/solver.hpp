// The inner optimiser of one outer round: minimises a Problem from a start point, in place.
#pragma once

#include <vector>

#include "mrpb/teb/problem.hpp"

namespace mrpb::teb {

struct SolveReport {
  bool ok = false;       // z holds a usable result
  int status = 0;        // the library's own return code
  int iterations = 0;    // solver iterations (Ipopt) or objective evaluations (NLopt)
  double objective = 0;  // f at the returned z
};

class Solver {
 public:
  virtual ~Solver() = default;
  // `z` holds the start point and receives the result; `max_iterations` is the per-round budget
  // (TEB's no_inner_iterations).
  virtual SolveReport solve(const Problem& problem, std::vector<double>& z, int max_iterations) = 0;
};

}  // namespace mrpb::teb
