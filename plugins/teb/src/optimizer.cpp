#include "mrpb/teb/optimizer.hpp"

namespace mrpb::teb {

OptimizeReport optimizeBand(Band& band, const TebConfig& cfg, const ProblemInputs& in,
                            Solver& solver, ReferenceSolve* reference) {
  OptimizeReport report;
  double weight_multiplier = 1.0;
  for (int round = 0; round < cfg.no_outer_iterations; ++round) {
    if (cfg.teb_autosize) {
      autoResize(band, cfg.dt_ref, cfg.dt_hysteresis, cfg.min_samples, cfg.max_samples,
                 !cfg.include_dynamic_obstacles);
    }
    const Problem problem(cfg, band, in, weight_multiplier);
    std::vector<double> z = problem.variables(band);
    const bool last = round + 1 == cfg.no_outer_iterations;
    std::vector<double> start = reference != nullptr && last ? z : std::vector<double>{};
    const SolveReport r = solver.solve(problem, z, cfg.no_inner_iterations);
    if (r.ok && !start.empty()) {
      const SolveReport ref = reference->solve(problem, start);
      if (ref.ok) report.objective_gap = relativeGap(r.objective, ref.objective);
    }
    report.status = r.status;
    report.iterations += r.iterations;
    report.objective = r.objective;
    report.obstacle_edges = problem.obstacleEdgeCount();
    if (!r.ok) return report;
    problem.store(z.data(), band);
    weight_multiplier *= cfg.weight_adapt_factor;
  }
  report.ok = true;
  return report;
}

}  // namespace mrpb::teb
