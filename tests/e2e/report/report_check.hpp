// Checks a folder written by `mrpb report` against the results database it was made from,
// by reimplementing the report's rules independently of scripts/report.py.
#pragma once

#include <filesystem>

namespace mrpb::testing {

// Adds a GoogleTest failure for every table cell, CSV row, plot or link that does not match:
// paper tables (d_o, p_o, T, C in ms, f_ps, f_vs, S of each planner's lowest seed; "-" exactly
// where the outcome is not success; bold exactly on the best shown value of a metric in a row),
// the summary table, one CSV row per episode and per call, the plots, and index.html linking
// every plot.
void expectReportMatchesDb(const std::filesystem::path& db, const std::filesystem::path& report);

}  // namespace mrpb::testing
