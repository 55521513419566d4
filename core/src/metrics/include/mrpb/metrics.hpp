// The MRPB 1.0 paper's metrics (section IV) and the extras users ask for, computed from an
// episode log. docs/metrics.md gives every formula, unit and edge case.
#pragma once

#include <cstddef>
#include <optional>
#include <span>

#include "mrpb/episode_log.hpp"
#include "mrpb/planner.h"

namespace mrpb {

struct MetricsDef {
  double safe_distance = 0.34;         // m, d_safe of p_o (twice the robot radius)
  double personal_space_inner = 0.45;  // m, intimate zone
  double personal_space_outer = 1.2;   // m, personal zone
  double deadline = 0.2;               // s, a call with c > deadline is a deadline miss
  // m, shortest collision-free path from start to goal; without it, the path-length ratio, SPL
  // and BARN score are NaN.
  std::optional<double> shortest_path_length = std::nullopt;
  double max_speed =
      MRPB_PAPER_ROBOT_MAX_VX;  // m/s, BARN's optimal time is shortest_path_length / max_speed
  // BARN clips the travel time to [min, max] x the optimal time: 2 is the rule since the 2023
  // BARN Challenge (barn_score); the ICRA 2022 rule's 4 is barn_score_2022, always reported too.
  double barn_clip_min = 2.0;
  double barn_clip_max = 8.0;
};

struct Metrics {
  std::size_t n = 0;  // log rows
  bool success = false;
  // Paper metrics.
  double d_o = 0.0;   // m, smallest clearance over the whole run (every world step)
  double p_o = 0.0;   // %, share of time with d <= safe_distance (d at the calls)
  double T = 0.0;     // s, travel time
  double C = 0.0;     // s, mean planning time per call (tables show ms)
  double f_ps = 0.0;  // m^2, path smoothness
  double f_vs = 0.0;  // m/s^2, velocity smoothness (mean |linear acceleration|)
  double S = 0.0;     // m, path length
  // MRPB's clearance (LogRow::d_mrpb) in the paper's d_o and p_o, for comparison with MRPB's
  // own metric program; NaN when the log has none.
  double d_o_mrpb = 0.0;  // m
  double p_o_mrpb = 0.0;  // %
  // Extras.
  double travelled = 0.0;          // m, the robot's path at world-step resolution (S: at calls)
  double f_as = 0.0;               // rad/s^2, mean |angular acceleration|
  double jerk = 0.0;               // m/s^3, mean |d(linear acceleration)/dt|
  double angle_over_length = 0.0;  // rad/m, total |heading change| / S
  double clearance_mean = 0.0;     // m, mean of d over the calls (the minimum is d_o)
  double compute_p50 = 0.0;        // s, percentiles of c (linear interpolation)
  double compute_p95 = 0.0;
  double compute_p99 = 0.0;
  double compute_max = 0.0;
  std::size_t deadline_misses = 0;         // calls with c > deadline
  double path_length_ratio = 0.0;          // travelled / shortest path length
  double spl = 0.0;                        // success * L / max(travelled, L)
  double barn_score = 0.0;                 // success * OT / clip(T, 2 OT, 8 OT)
  double barn_score_2022 = 0.0;            // success * OT / clip(T, 4 OT, 8 OT)
  double person_d_min = 0.0;               // m, closest distance to a pedestrian surface
  double personal_space_time_inner = 0.0;  // s with person_d < personal_space_inner
  double personal_space_time_outer = 0.0;  // s with person_d < personal_space_outer
  double ttc_min = 0.0;                    // s, minimum time to collision
};

// Rows must have strictly increasing t (mrpb::Error otherwise). Fewer than 2 or 3 rows give the
// documented degenerate values (docs/metrics.md), never NaN from a division by zero.
Metrics computeMetrics(std::span<const LogRow> rows, const MetricsDef& def, bool success);

}  // namespace mrpb
