// The MRPB 1.0 paper's findings (section V) checked one by one against a results database: for
// each claim, the share of tests where it holds in the paper's Tables II-IV and in ours, paired
// per test, with the median difference and its bootstrap interval. `mrpb reproduce` writes them
// into the database's `claims` table and as markdown; docs/reproduction.md shows the result.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "mrpb/analysis.hpp"

namespace mrpb {

struct ClaimResult {
  std::string solver;                    // the TEB label compared with DWA's
  std::string id;                        // e.g. "clearance"
  std::string statement;                 // the claim as the paper states it
  std::string metric;                    // its metric, or "success"
  int paper_holds = 0, paper_tests = 0;  // tests where it holds / tests it can be judged on
  int ours_holds = 0, ours_tests = 0;
  double median = kNotANumber;  // TEB - DWA over our paired tests, in the metric's unit
  Interval ci;                  // 95 % percentile bootstrap of that median
  // Ours: kHolds when it holds in more than half of the tests it can be judged on and the
  // median difference's interval lies on the claimed side of 0 (for flexibility: more tests
  // that only DWA failed than only TEB failed); kMostly when only the first is true.
  enum class Verdict { kHolds, kMostly, kDoesNotHold };
  Verdict verdict = Verdict::kDoesNotHold;
};

// "holds", "holds in most tests (median difference not significant)", "does not hold".
const char* verdictText(ClaimResult::Verdict v);

// Every claim for each TEB label against the DWA label, from the episodes of `results` (one
// setup: the labels must name one planner configuration each).
std::vector<ClaimResult> paperClaims(const Results& results, const std::string& dwa,
                                     const std::vector<std::string>& tebs);

// Replaces the database's `claims` table (docs/results-database.md) with these rows.
void writeClaims(const std::filesystem::path& db, const std::vector<ClaimResult>& claims,
                 const std::string& setup_id);

// A markdown table, one row per claim and solver.
std::string claimsMarkdown(const std::vector<ClaimResult>& claims);

}  // namespace mrpb
