// The one list of reported metrics: name, unit, which way is better, what it means. The results
// database copies it into its `metric_info` table, and the report scripts read it from there,
// so a metric is named, ordered and ranked the same everywhere.
#pragma once

#include <span>
#include <vector>

#include "mrpb/metrics.hpp"

namespace mrpb {

enum class Better { kLower, kHigher };

struct MetricInfo {
  const char* name;   // e.g. "d_o"
  const char* unit;   // as reported, e.g. "ms" for C (the Metrics struct holds seconds)
  const char* group;  // safety, efficiency, smoothness, path, compute, people
  bool paper;         // one of the MRPB paper's seven
  Better better;
  const char* description;          // one sentence, for table legends
  double (*value)(const Metrics&);  // in `unit`
};

// Report order: the paper's seven first (d_o m, p_o %, T s, C ms, f_ps m^2, f_vs m/s^2, S m).
std::span<const MetricInfo> metricRegistry();
// The registry entry of a name, or nullptr.
const MetricInfo* findMetric(const char* name);

struct MetricField {
  const char* name;
  const char* unit;
  double value;  // in `unit`
  bool paper;
  bool lower_is_better;
};

std::vector<MetricField> metricFields(const Metrics& m);

}  // namespace mrpb
