#include "mrpb/metric_fields.hpp"

namespace mrpb {

std::vector<MetricField> metricFields(const Metrics& m) {
  constexpr double kMs = 1000.0;
  return {
      {"d_o", "m", m.d_o, true, false},
      {"p_o", "%", m.p_o, true, true},
      {"T", "s", m.T, true, true},
      {"C", "ms", m.C * kMs, true, true},
      {"f_ps", "m^2", m.f_ps, true, true},
      {"f_vs", "m/s^2", m.f_vs, true, true},
      {"S", "m", m.S, true, true},
      {"f_as", "rad/s^2", m.f_as, false, true},
      {"jerk", "m/s^3", m.jerk, false, true},
      {"angle_over_length", "rad/m", m.angle_over_length, false, true},
      {"clearance_mean", "m", m.clearance_mean, false, false},
      {"C_p50", "ms", m.compute_p50 * kMs, false, true},
      {"C_p95", "ms", m.compute_p95 * kMs, false, true},
      {"C_p99", "ms", m.compute_p99 * kMs, false, true},
      {"C_max", "ms", m.compute_max * kMs, false, true},
      {"deadline_misses", "calls", static_cast<double>(m.deadline_misses), false, true},
      {"path_length_ratio", "", m.path_length_ratio, false, true},
      {"spl", "", m.spl, false, false},
      {"barn_score", "", m.barn_score, false, false},
      {"person_d_min", "m", m.person_d_min, false, false},
      {"personal_space_time_inner", "s", m.personal_space_time_inner, false, true},
      {"personal_space_time_outer", "s", m.personal_space_time_outer, false, true},
      {"ttc_min", "s", m.ttc_min, false, false},
  };
}

}  // namespace mrpb
