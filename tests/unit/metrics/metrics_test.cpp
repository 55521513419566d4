#include "mrpb/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "mrpb/error.hpp"

namespace mrpb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A four-call log whose metrics are worked out by hand below.
std::vector<LogRow> handLog() {
  return {
      {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.010, 2.0, kInf},
      {0.2, 0.1, 0.0, 0.1, 0.5, 0.5, 0.3, 0.030, 1.0, 5.0},
      {0.4, 0.2, 0.1, 0.3, 0.5, 0.5, 0.2, 0.250, 0.4, 2.0},
      {0.8, 0.2, 0.4, -0.1, 0.3, -1.0, 0.6, 0.020, 1.5, kInf},
  };
}

TEST(ComputeMetrics, PaperMetricsOfAHandLog) {
  const Metrics m = computeMetrics(handLog(), {}, true);
  EXPECT_EQ(m.n, 4U);
  EXPECT_DOUBLE_EQ(m.d_o, 0.2);
  // d <= 0.34 at calls 2 and 3: [0.2, 0.4) and [0.4, 0.8) of T = 0.8.
  EXPECT_DOUBLE_EQ(m.p_o, 75.0);
  EXPECT_DOUBLE_EQ(m.T, 0.8);
  EXPECT_DOUBLE_EQ(m.C, 0.31 / 4.0);
  // Second differences (0, 0.1) and (-0.1, 0.2).
  EXPECT_DOUBLE_EQ(m.f_ps, 0.01 + 0.05);
  // Accelerations 2.5, 0, -0.5.
  EXPECT_DOUBLE_EQ(m.f_vs, 1.0);
  EXPECT_DOUBLE_EQ(m.S, 0.1 + std::sqrt(0.02) + 0.3);
}

TEST(ComputeMetrics, ExtrasOfAHandLog) {
  const Metrics m = computeMetrics(handLog(), {}, true);
  // Angular accelerations 2.5, 0, -3.75.
  EXPECT_DOUBLE_EQ(m.f_as, 6.25 / 3.0);
  // Accelerations at t = 0.1, 0.3, 0.6: jerks -2.5 / 0.2 and -0.5 / 0.3.
  EXPECT_DOUBLE_EQ(m.jerk, (12.5 + 0.5 / 0.3) / 2.0);
  EXPECT_DOUBLE_EQ(m.angle_over_length, 0.7 / m.S);
  EXPECT_DOUBLE_EQ(m.clearance_mean, 0.4);
  // Sorted c: 0.01 0.02 0.03 0.25.
  EXPECT_DOUBLE_EQ(m.compute_p50, 0.025);
  EXPECT_DOUBLE_EQ(m.compute_p95, 0.03 + 0.85 * 0.22);
  EXPECT_DOUBLE_EQ(m.compute_p99, 0.03 + 0.97 * 0.22);
  EXPECT_DOUBLE_EQ(m.compute_max, 0.25);
  EXPECT_EQ(m.deadline_misses, 1U);
  EXPECT_DOUBLE_EQ(m.person_d_min, 0.4);
  EXPECT_DOUBLE_EQ(m.personal_space_time_inner, 0.4);
  EXPECT_DOUBLE_EQ(m.personal_space_time_outer, 0.6);
  EXPECT_DOUBLE_EQ(m.ttc_min, 2.0);
  EXPECT_TRUE(std::isnan(m.path_length_ratio));
  EXPECT_TRUE(std::isnan(m.spl));
  EXPECT_TRUE(std::isnan(m.barn_score));
}

TEST(ComputeMetrics, AgainstAShortestPath) {
  const MetricsDef def{.shortest_path_length = 0.5};
  const Metrics won = computeMetrics(handLog(), def, true);
  const double s = 0.1 + std::sqrt(0.02) + 0.3;  // S stands for the travelled length here
  EXPECT_DOUBLE_EQ(won.path_length_ratio, s / 0.5);
  EXPECT_DOUBLE_EQ(won.spl, 0.5 / s);
  // OT = 0.5 / 0.55; T = 0.8 is clipped up to 2 OT, so the score is 1/2 (1/4 with the ICRA
  // 2022 clip at 4 OT).
  EXPECT_DOUBLE_EQ(won.barn_score, 0.5);
  EXPECT_DOUBLE_EQ(won.barn_score_2022, 0.25);
  const Metrics lost = computeMetrics(handLog(), def, false);
  EXPECT_DOUBLE_EQ(lost.path_length_ratio, s / 0.5);
  EXPECT_EQ(lost.spl, 0.0);
  EXPECT_EQ(lost.barn_score, 0.0);
}

TEST(ComputeMetrics, ClearanceBetweenCallsCountsForDoButNotForPo) {
  std::vector<LogRow> rows = handLog();
  rows[0].d_min = 0.18;  // the robot came closest between the first two calls
  const Metrics m = computeMetrics(rows, {}, true);
  EXPECT_DOUBLE_EQ(m.d_o, 0.18);
  EXPECT_DOUBLE_EQ(m.p_o, 75.0) << "p_o is the paper's: d at the calls";
  EXPECT_DOUBLE_EQ(m.clearance_mean, (0.5 + 0.3 + 0.2 + 0.6) / 4.0);
}

TEST(ComputeMetrics, MrpbClearanceGivesItsOwnDoAndPo) {
  std::vector<LogRow> rows = handLog();
  EXPECT_TRUE(std::isnan(computeMetrics(rows, {}, true).d_o_mrpb)) << "not measured";
  const double mrpb[] = {0.55, 0.35, 0.25, 0.65};  // cell centres: farther than the surface
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i].d_mrpb = mrpb[i];
  const Metrics m = computeMetrics(rows, {}, true);
  EXPECT_DOUBLE_EQ(m.d_o_mrpb, 0.25);
  EXPECT_DOUBLE_EQ(m.p_o_mrpb, 50.0);  // only [0.4, 0.8) is unsafe
  EXPECT_DOUBLE_EQ(m.d_o, 0.2);
}

TEST(ComputeMetrics, TravelledLengthIsTheWorldStepsSumAndTheRatioUsesIt) {
  std::vector<LogRow> rows = handLog();
  const double S = 0.1 + std::sqrt(0.02) + 0.3;
  EXPECT_DOUBLE_EQ(computeMetrics(rows, {}, true).travelled, S) << "without travel: S";
  const double travel[] = {0.11, 0.15, 0.32, 0.05};  // the last call's period to the arrival
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i].travel = travel[i];
  const Metrics m = computeMetrics(rows, {.shortest_path_length = 0.5}, true);
  EXPECT_DOUBLE_EQ(m.travelled, 0.63);
  EXPECT_DOUBLE_EQ(m.path_length_ratio, 0.63 / 0.5);
  EXPECT_DOUBLE_EQ(m.spl, 0.5 / 0.63);
  EXPECT_DOUBLE_EQ(m.S, S) << "S stays the paper's";
}

TEST(ComputeMetrics, BarnScoreBetweenTheClips) {
  // OT = 1 / 0.5 = 2 s; T = 10 s lies in [8, 16]: score 2 / 10.
  const std::vector<LogRow> rows = {{.t = 0.0}, {.t = 10.0, .x = 1.0}};
  const Metrics m = computeMetrics(rows, {.shortest_path_length = 1.0, .max_speed = 0.5}, true);
  EXPECT_DOUBLE_EQ(m.barn_score, 0.2);
  EXPECT_DOUBLE_EQ(m.spl, 1.0);
  const Metrics slow = computeMetrics(std::vector<LogRow>{{.t = 0.0}, {.t = 40.0, .x = 1.0}},
                                      {.shortest_path_length = 1.0, .max_speed = 0.5}, true);
  EXPECT_DOUBLE_EQ(slow.barn_score, 2.0 / 16.0);
}

std::vector<LogRow> clearanceLog(const std::vector<double>& t, const std::vector<double>& d) {
  std::vector<LogRow> rows;
  for (std::size_t i = 0; i < t.size(); ++i) rows.push_back({.t = t[i], .d = d[i]});
  return rows;
}

TEST(UnsafePercent, StretchOpenAtTheEndCounts) {
  const Metrics m = computeMetrics(clearanceLog({0, 1, 2, 3}, {1, 1, 0.1, 0.1}), {}, true);
  EXPECT_DOUBLE_EQ(m.p_o, 100.0 / 3.0);
}

TEST(UnsafePercent, OneSampleStretchCountsItsInterval) {
  const Metrics m = computeMetrics(clearanceLog({0, 1, 2, 4}, {1, 0.1, 1, 1}), {}, true);
  EXPECT_DOUBLE_EQ(m.p_o, 25.0);
}

TEST(UnsafePercent, OnlyTheLastSampleUnsafeHasNoDuration) {
  const Metrics m = computeMetrics(clearanceLog({0, 1, 2}, {1, 1, 0.1}), {}, true);
  EXPECT_EQ(m.p_o, 0.0);
}

TEST(UnsafePercent, NeverAndAlwaysUnsafe) {
  EXPECT_EQ(computeMetrics(clearanceLog({0, 0.2, 0.7}, {1, 0.35, 2}), {}, true).p_o, 0.0);
  EXPECT_DOUBLE_EQ(computeMetrics(clearanceLog({0, 0.2, 0.7}, {0.34, 0.1, 0}), {}, true).p_o,
                   100.0);
}

TEST(UnsafePercent, ThresholdIsInclusiveAndConfigurable) {
  const auto rows = clearanceLog({0, 1, 2}, {0.5, 1, 1});
  EXPECT_DOUBLE_EQ(computeMetrics(rows, {.safe_distance = 0.5}, true).p_o, 50.0);
  EXPECT_EQ(computeMetrics(rows, {.safe_distance = 0.49}, true).p_o, 0.0);
}

TEST(ComputeMetrics, EmptyLog) {
  const Metrics m = computeMetrics({}, {.shortest_path_length = 2.0}, true);
  EXPECT_EQ(m.n, 0U);
  EXPECT_EQ(m.d_o, kInf);
  EXPECT_EQ(m.clearance_mean, kInf);
  EXPECT_EQ(m.p_o, 0.0);
  EXPECT_EQ(m.T, 0.0);
  EXPECT_EQ(m.C, 0.0);
  EXPECT_EQ(m.S, 0.0);
  EXPECT_EQ(m.f_ps, 0.0);
  EXPECT_EQ(m.f_vs, 0.0);
  EXPECT_EQ(m.jerk, 0.0);
  EXPECT_EQ(m.angle_over_length, 0.0);
  EXPECT_EQ(m.compute_p99, 0.0);
  EXPECT_EQ(m.compute_max, 0.0);
  EXPECT_EQ(m.deadline_misses, 0U);
  EXPECT_EQ(m.person_d_min, kInf);
  EXPECT_EQ(m.ttc_min, kInf);
  EXPECT_EQ(m.path_length_ratio, 0.0);
}

TEST(ComputeMetrics, SingleRow) {
  const std::vector<LogRow> rows = {
      {.t = 3.0, .x = 1.0, .v = 0.4, .d = 0.2, .c = 0.3, .person_d = 0.3, .ttc = 1.5}};
  const Metrics m = computeMetrics(rows, {}, true);
  EXPECT_EQ(m.T, 0.0);
  EXPECT_EQ(m.d_o, 0.2);
  EXPECT_EQ(m.p_o, 100.0);  // no duration: the share of unsafe samples
  EXPECT_EQ(m.C, 0.3);
  EXPECT_EQ(m.compute_p50, 0.3);
  EXPECT_EQ(m.deadline_misses, 1U);
  EXPECT_EQ(m.f_vs, 0.0);
  EXPECT_EQ(m.S, 0.0);
  EXPECT_EQ(m.personal_space_time_inner, 0.0);
  EXPECT_EQ(m.person_d_min, 0.3);
  EXPECT_EQ(m.ttc_min, 1.5);
}

TEST(ComputeMetrics, TwoRows) {
  const std::vector<LogRow> rows = {{.t = 1.0, .v = 0.1, .omega = 0.0, .d = 1.0},
                                    {.t = 1.5, .x = 3.0, .y = 4.0, .v = 0.3, .omega = -0.5}};
  const Metrics m = computeMetrics(rows, {}, true);
  EXPECT_DOUBLE_EQ(m.T, 0.5);
  EXPECT_DOUBLE_EQ(m.S, 5.0);
  EXPECT_EQ(m.f_ps, 0.0);
  EXPECT_DOUBLE_EQ(m.f_vs, 0.4);
  EXPECT_DOUBLE_EQ(m.f_as, 1.0);
  EXPECT_EQ(m.jerk, 0.0);
  EXPECT_DOUBLE_EQ(m.p_o, 0.0);  // only the last sample is unsafe (d = 0)
}

TEST(ComputeMetrics, HeadingChangeWrapsAroundPi) {
  const std::vector<LogRow> rows = {{.t = 0.0, .theta = 3.1}, {.t = 1.0, .x = 2.0, .theta = -3.1}};
  const Metrics m = computeMetrics(rows, {}, true);
  EXPECT_NEAR(m.angle_over_length, (2.0 * M_PI - 6.2) / 2.0, 1e-12);
}

TEST(ComputeMetrics, TurningOnTheSpotHasInfiniteAngleOverLength) {
  const std::vector<LogRow> rows = {{.t = 0.0, .theta = 0.0}, {.t = 1.0, .theta = 1.0}};
  EXPECT_EQ(computeMetrics(rows, {}, true).angle_over_length, kInf);
}

TEST(ComputeMetrics, DeadlineIsStrict) {
  const std::vector<LogRow> rows = {{.t = 0.0, .c = 0.2}, {.t = 1.0, .c = 0.21}};
  EXPECT_EQ(computeMetrics(rows, {}, true).deadline_misses, 1U);
  EXPECT_EQ(computeMetrics(rows, {.deadline = 0.1}, true).deadline_misses, 2U);
}

TEST(ComputeMetrics, RejectsTimeThatDoesNotIncrease) {
  const std::vector<LogRow> rows = {{.t = 0.0}, {.t = 0.2}, {.t = 0.2}};
  try {
    computeMetrics(rows, {}, true);
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("row 3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mrpb
