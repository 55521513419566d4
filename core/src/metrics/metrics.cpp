#include "mrpb/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "mrpb/error.hpp"
#include "mrpb/geometry.hpp"
#include "mrpb/statistics.hpp"

namespace mrpb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void checkTimesIncrease(std::span<const LogRow> rows) {
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (!(rows[i].t > rows[i - 1].t)) {
      throw Error("episode log row " + std::to_string(i + 1) +
                  ": t = " + std::to_string(rows[i].t) +
                  " does not increase over the previous row's " + std::to_string(rows[i - 1].t));
    }
  }
}

// Seconds spent where `inside` holds: sample i stands for [t_i, t_{i+1}), the last for nothing.
template <class Pred>
double timeWhere(std::span<const LogRow> rows, Pred inside) {
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    if (inside(rows[i])) total += rows[i + 1].t - rows[i].t;
  }
  return total;
}

double unsafePercent(std::span<const LogRow> rows, double LogRow::*d, double safe_distance,
                     double travel_time) {
  const auto unsafe = [&](const LogRow& r) { return r.*d <= safe_distance; };
  if (travel_time > 0.0) return 100.0 * timeWhere(rows, unsafe) / travel_time;
  // A single sample has no duration: report whether it was unsafe.
  return rows.empty()
             ? 0.0
             : 100.0 * static_cast<double>(std::count_if(rows.begin(), rows.end(), unsafe)) /
                   static_cast<double>(rows.size());
}

double pathLength(std::span<const LogRow> rows) {
  double s = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    s += std::hypot(rows[i].x - rows[i - 1].x, rows[i].y - rows[i - 1].y);
  }
  return s;
}

// sum over the interior vertices of || x_{i+1} - 2 x_i + x_{i-1} ||^2 (Dolgov et al.).
double pathSmoothness(std::span<const LogRow> rows) {
  double f = 0.0;
  for (std::size_t i = 1; i + 1 < rows.size(); ++i) {
    const double ax = rows[i + 1].x - 2.0 * rows[i].x + rows[i - 1].x;
    const double ay = rows[i + 1].y - 2.0 * rows[i].y + rows[i - 1].y;
    f += ax * ax + ay * ay;
  }
  return f;
}

// Finite-difference rates of one field between consecutive rows, at the interval midpoints.
template <class Field>
std::vector<double> rates(std::span<const LogRow> rows, Field field) {
  std::vector<double> r;
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    r.push_back((field(rows[i + 1]) - field(rows[i])) / (rows[i + 1].t - rows[i].t));
  }
  return r;
}

double meanAbs(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  double sum = 0.0;
  for (const double v : values) sum += std::abs(v);
  return sum / static_cast<double>(values.size());
}

double meanAbsJerk(std::span<const LogRow> rows) {
  const std::vector<double> acc = rates(rows, [](const LogRow& r) { return r.v; });
  std::vector<double> jerk;
  for (std::size_t i = 0; i + 1 < acc.size(); ++i) {
    // The accelerations sit at the midpoints of [t_i, t_{i+1}] and [t_{i+1}, t_{i+2}].
    const double dt = 0.5 * (rows[i + 2].t - rows[i].t);
    jerk.push_back((acc[i + 1] - acc[i]) / dt);
  }
  return meanAbs(jerk);
}

double angleOverLength(std::span<const LogRow> rows, double length) {
  double turned = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    turned += std::abs(normalizeAngle(rows[i].theta - rows[i - 1].theta));
  }
  if (length > 0.0) return turned / length;
  return turned > 0.0 ? kInf : 0.0;
}

// Type 7, as numpy; an empty log has percentiles 0 (docs/metrics.md, short logs).
double percentile(const std::vector<double>& sorted, double p) {
  return sorted.empty() ? 0.0 : quantileSorted(sorted, p);
}

void computeTimes(std::span<const LogRow> rows, const MetricsDef& def, Metrics& m) {
  std::vector<double> c;
  for (const LogRow& r : rows) c.push_back(r.c);
  std::sort(c.begin(), c.end());
  double sum = 0.0;
  for (const double v : c) sum += v;
  m.C = c.empty() ? 0.0 : sum / static_cast<double>(c.size());
  m.compute_p50 = percentile(c, 0.50);
  m.compute_p95 = percentile(c, 0.95);
  m.compute_p99 = percentile(c, 0.99);
  m.compute_max = c.empty() ? 0.0 : c.back();
  m.deadline_misses = static_cast<std::size_t>(
      std::count_if(c.begin(), c.end(), [&](double v) { return v > def.deadline; }));
}

// MRPB's clearance where every row has it, else NaN.
void computeMrpbClearance(std::span<const LogRow> rows, const MetricsDef& def, Metrics& m) {
  const bool measured =
      std::none_of(rows.begin(), rows.end(), [](const LogRow& r) { return std::isnan(r.d_mrpb); });
  if (!measured) {
    m.d_o_mrpb = m.p_o_mrpb = kNaN;
    return;
  }
  m.d_o_mrpb = kInf;
  for (const LogRow& r : rows) m.d_o_mrpb = std::min(m.d_o_mrpb, r.d_mrpb);
  m.p_o_mrpb = unsafePercent(rows, &LogRow::d_mrpb, def.safe_distance, m.T);
}

void computeClearance(std::span<const LogRow> rows, const MetricsDef& def, Metrics& m) {
  m.d_o = kInf;
  m.person_d_min = kInf;
  m.ttc_min = kInf;
  double sum = 0.0;
  for (const LogRow& r : rows) {
    m.d_o = std::min({m.d_o, r.d, r.d_min});
    m.person_d_min = std::min(m.person_d_min, r.person_d);
    m.ttc_min = std::min(m.ttc_min, r.ttc);
    sum += r.d;
  }
  m.clearance_mean = rows.empty() ? kInf : sum / static_cast<double>(rows.size());
  m.p_o = unsafePercent(rows, &LogRow::d, def.safe_distance, m.T);
  computeMrpbClearance(rows, def, m);
  m.personal_space_time_inner =
      timeWhere(rows, [&](const LogRow& r) { return r.person_d < def.personal_space_inner; });
  m.personal_space_time_outer =
      timeWhere(rows, [&](const LogRow& r) { return r.person_d < def.personal_space_outer; });
}

// The path at world-step resolution where every row measured its period, else the calls' S.
double travelledLength(std::span<const LogRow> rows, double S) {
  double sum = 0.0;
  for (const LogRow& r : rows) {
    if (std::isnan(r.travel)) return S;
    sum += r.travel;
  }
  return sum;
}

// SPL: Anderson et al., "On Evaluation of Embodied Navigation Agents" (2018), per episode
// S_i l_i / max(p_i, l_i). BARN: the BARN Challenge's navigation metric (the-barn-challenge
// run.py): 1_success * OT / clip(AT, 2 OT, 8 OT) with OT = path length / max speed; the ICRA
// 2022 rules clipped at 4 OT (barn_score_2022).
void computeAgainstShortestPath(const MetricsDef& def, Metrics& m) {
  const double length = def.shortest_path_length.value_or(kNaN);
  if (!(length > 0.0)) {
    m.path_length_ratio = m.spl = m.barn_score = m.barn_score_2022 = kNaN;
    return;
  }
  const double won = m.success ? 1.0 : 0.0;
  m.path_length_ratio = m.travelled / length;
  m.spl = won * length / std::max(m.travelled, length);
  const double optimal_time = length / def.max_speed;
  m.barn_score =
      won * optimal_time /
      std::clamp(m.T, def.barn_clip_min * optimal_time, def.barn_clip_max * optimal_time);
  constexpr double kIcra2022ClipMin = 4.0;
  m.barn_score_2022 = won * optimal_time /
                      std::clamp(m.T, kIcra2022ClipMin * optimal_time,
                                 std::max(kIcra2022ClipMin, def.barn_clip_max) * optimal_time);
}

}  // namespace

Metrics computeMetrics(std::span<const LogRow> rows, const MetricsDef& def, bool success) {
  checkTimesIncrease(rows);
  Metrics m;
  m.n = rows.size();
  m.success = success;
  m.T = rows.empty() ? 0.0 : rows.back().t - rows.front().t;
  m.S = pathLength(rows);
  m.travelled = travelledLength(rows, m.S);
  m.f_ps = pathSmoothness(rows);
  m.f_vs = meanAbs(rates(rows, [](const LogRow& r) { return r.v; }));
  m.f_as = meanAbs(rates(rows, [](const LogRow& r) { return r.omega; }));
  m.jerk = meanAbsJerk(rows);
  m.angle_over_length = angleOverLength(rows, m.S);
  computeTimes(rows, def, m);
  computeClearance(rows, def, m);
  computeAgainstShortestPath(def, m);
  return m;
}

}  // namespace mrpb
