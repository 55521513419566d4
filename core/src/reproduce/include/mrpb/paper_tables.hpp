// The MRPB 1.0 paper's results (Tables II, III and IV, section V): per test, DWA's and TEB's seven
// metrics, as printed. The paper's tests used other start and goal poses than the repository's
// (5 per scenario for (a)-(c)), so they compare with ours in aggregate, not test by test.
#pragma once

#include <array>
#include <span>

namespace mrpb {

// Columns in the paper's order: d_o (m), p_o (%), T (s), C (ms), f_ps (m^2), f_vs (m/s^2), S (m).
inline constexpr std::array<const char*, 7> kPaperMetrics = {"d_o",  "p_o",  "T", "C",
                                                             "f_ps", "f_vs", "S"};

struct PaperTest {
  const char* family;    // static, partially_unknown, dynamic
  const char* scenario;  // the MRPB name of the paper's scenario letter
  int test;
  // NaN where the planner did not reach the goal ("-" in the paper).
  std::array<double, 7> dwa;
  std::array<double, 7> teb;
};

std::span<const PaperTest> paperTables();

}  // namespace mrpb
