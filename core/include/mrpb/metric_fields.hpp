// Every metric of a Metrics under its reported name and unit, in report order: the paper's
// seven first (d_o m, p_o %, T s, C ms, f_ps m^2, f_vs m/s^2, S m), then the extras.
#pragma once

#include <vector>

#include "mrpb/metrics.hpp"

namespace mrpb {

struct MetricField {
  const char* name;  // e.g. "d_o"
  const char* unit;  // e.g. "m"
  double value;      // in `unit` (C is converted from s to ms)
  bool paper;        // one of the paper's seven
  bool lower_is_better;
};

std::vector<MetricField> metricFields(const Metrics& m);

}  // namespace mrpb
