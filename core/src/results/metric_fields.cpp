#include "mrpb/metric_fields.hpp"

#include <array>
#include <cstring>

namespace mrpb {

namespace {

constexpr double kMs = 1000.0;
constexpr Better kLow = Better::kLower;
constexpr Better kHigh = Better::kHigher;

// clang-format off
constexpr std::array kRegistry = {
  MetricInfo{"d_o", "m", "safety", true, kHigh,
    "smallest distance from the robot's centre to an obstacle surface over the run, at every world step",
    [](const Metrics& m) { return m.d_o; }},
  MetricInfo{"p_o", "%", "safety", true, kLow,
    "share of the travel time with the clearance at the calls at or below d_safe",
    [](const Metrics& m) { return m.p_o; }},
  MetricInfo{"T", "s", "efficiency", true, kLow,
    "travel time, first call to last call",
    [](const Metrics& m) { return m.T; }},
  MetricInfo{"C", "ms", "compute", true, kLow,
    "mean wall-clock time of a plan() call",
    [](const Metrics& m) { return m.C * kMs; }},
  MetricInfo{"f_ps", "m^2", "smoothness", true, kLow,
    "path smoothness: sum of squared second differences of the positions at the calls",
    [](const Metrics& m) { return m.f_ps; }},
  MetricInfo{"f_vs", "m/s^2", "smoothness", true, kLow,
    "velocity smoothness: mean absolute linear acceleration between calls",
    [](const Metrics& m) { return m.f_vs; }},
  MetricInfo{"S", "m", "path", true, kLow,
    "path length through the positions at the calls",
    [](const Metrics& m) { return m.S; }},
  MetricInfo{"d_o_mrpb", "m", "safety", false, kHigh,
    "d_o by MRPB's definition: distance transform to obstacle cell centres, at the calls",
    [](const Metrics& m) { return m.d_o_mrpb; }},
  MetricInfo{"p_o_mrpb", "%", "safety", false, kLow,
    "p_o with MRPB's clearance",
    [](const Metrics& m) { return m.p_o_mrpb; }},
  MetricInfo{"travelled", "m", "path", false, kLow,
    "path length at world-step resolution, to the arrival",
    [](const Metrics& m) { return m.travelled; }},
  MetricInfo{"f_as", "rad/s^2", "smoothness", false, kLow,
    "mean absolute angular acceleration between calls",
    [](const Metrics& m) { return m.f_as; }},
  MetricInfo{"jerk", "m/s^3", "smoothness", false, kLow,
    "mean absolute rate of change of the linear acceleration",
    [](const Metrics& m) { return m.jerk; }},
  MetricInfo{"angle_over_length", "rad/m", "smoothness", false, kLow,
    "total absolute heading change per metre of S",
    [](const Metrics& m) { return m.angle_over_length; }},
  MetricInfo{"clearance_mean", "m", "safety", false, kHigh,
    "mean clearance at the calls",
    [](const Metrics& m) { return m.clearance_mean; }},
  MetricInfo{"C_p50", "ms", "compute", false, kLow,
    "median plan() time",
    [](const Metrics& m) { return m.compute_p50 * kMs; }},
  MetricInfo{"C_p95", "ms", "compute", false, kLow,
    "95th percentile of the plan() time",
    [](const Metrics& m) { return m.compute_p95 * kMs; }},
  MetricInfo{"C_p99", "ms", "compute", false, kLow,
    "99th percentile of the plan() time",
    [](const Metrics& m) { return m.compute_p99 * kMs; }},
  MetricInfo{"C_max", "ms", "compute", false, kLow,
    "longest plan() call",
    [](const Metrics& m) { return m.compute_max * kMs; }},
  MetricInfo{"deadline_misses", "calls", "compute", false, kLow,
    "plan() calls longer than the control period",
    [](const Metrics& m) { return static_cast<double>(m.deadline_misses); }},
  MetricInfo{"path_length_ratio", "", "path", false, kLow,
    "travelled over the shortest collision-free path of the robot's disc to the goal region",
    [](const Metrics& m) { return m.path_length_ratio; }},
  MetricInfo{"spl", "", "path", false, kHigh,
    "success weighted by path length (Anderson et al. 2018), against the same shortest path",
    [](const Metrics& m) { return m.spl; }},
  MetricInfo{"barn_score", "", "efficiency", false, kHigh,
    "BARN Challenge score: success x optimal time / travel time clipped to [2, 8] optimal times",
    [](const Metrics& m) { return m.barn_score; }},
  MetricInfo{"barn_score_2022", "", "efficiency", false, kHigh,
    "BARN score by the ICRA 2022 rule: travel time clipped to [4, 8] optimal times",
    [](const Metrics& m) { return m.barn_score_2022; }},
  MetricInfo{"person_d_min", "m", "people", false, kHigh,
    "closest distance from the robot's centre to a pedestrian's surface",
    [](const Metrics& m) { return m.person_d_min; }},
  MetricInfo{"personal_space_time_inner", "s", "people", false, kLow,
    "time with a pedestrian closer than 0.45 m (intimate zone)",
    [](const Metrics& m) { return m.personal_space_time_inner; }},
  MetricInfo{"personal_space_time_outer", "s", "people", false, kLow,
    "time with a pedestrian closer than 1.2 m (personal zone)",
    [](const Metrics& m) { return m.personal_space_time_outer; }},
  MetricInfo{"ttc_min", "s", "people", false, kHigh,
    "smallest constant-velocity time to collision with a pedestrian",
    [](const Metrics& m) { return m.ttc_min; }},
};
// clang-format on

}  // namespace

std::span<const MetricInfo> metricRegistry() { return kRegistry; }

const MetricInfo* findMetric(const char* name) {
  for (const MetricInfo& m : kRegistry)
    if (std::strcmp(m.name, name) == 0) return &m;
  return nullptr;
}

std::vector<MetricField> metricFields(const Metrics& m) {
  std::vector<MetricField> out;
  for (const MetricInfo& i : kRegistry)
    out.push_back({i.name, i.unit, i.value(m), i.paper, i.better == Better::kLower});
  return out;
}

}  // namespace mrpb
