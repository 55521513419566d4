// Checks a folder written by `mrpb report` against the results database it was made from,
// by reimplementing the report's rules independently of scripts/report.py.
#pragma once

#include <filesystem>

namespace mrpb::testing {

// Adds a GoogleTest failure for every table cell, CSV row, plot or link that does not match:
// the per-test paper tables (each label's lowest seed, "-" exactly where the outcome is not
// success, bold exactly on the best shown value of a metric in a row, every label and paper
// metric in exactly one column, no table wider than 8 value columns), the success table, the
// per-family tables (median and quartiles over successes), the paired tables (common successes,
// median difference, W/T/L), no column empty where the database holds values for it, one CSV row
// per episode and per call, every plot shown, and the parts in top-down order.
void expectReportMatchesDb(const std::filesystem::path& db, const std::filesystem::path& report);

}  // namespace mrpb::testing
