// The claim table is computed from the database: a hand-made one where each claim's verdict is
// known.
#include "mrpb/claims.hpp"

#include <gtest/gtest.h>

#include "mrpb/machine_info.hpp"
#include "mrpb/results_db.hpp"
#include "sqlite_rows.hpp"
#include "test_scenes.hpp"

namespace mrpb {
namespace {

struct Values {
  double d_o, T, C, S;
};

EpisodeRecord record(const std::string& planner, const std::string& test, bool success,
                     const Values& v) {
  EpisodeRecord r;
  r.key = {planner, "cfg" + planner, "setup1", "office02", test, 1};
  r.suite = "unit";
  r.planner_version = "1";
  r.preset = "paper";
  r.setup_json = "{}";
  r.family = "static";
  r.started = r.finished = "2026-01-01T00:00:00+0000";
  r.result.outcome = success ? Outcome::kSuccess : Outcome::kNoProgress;
  Metrics& m = r.result.metrics;
  m.success = success;
  m.d_o = v.d_o, m.T = v.T, m.C = v.C / 1000.0, m.S = v.S;
  m.p_o = 5.0, m.f_ps = 0.1, m.f_vs = 0.1;
  return r;
}

class Claims : public ::testing::Test {
 protected:
  void SetUp() override {
    db_ = testing::freshDir("claims") / "r.db";
    ResultsDb db(db_);
    // Three tests both succeed in: TEB keeps more clearance in all three, is faster in one,
    // computes longer in all, drives further in two; a fourth only TEB succeeds in.
    const Values dwa[] = {{0.20, 50, 0.2, 20}, {0.21, 60, 0.2, 25}, {0.22, 70, 0.2, 30}};
    const Values teb[] = {{0.30, 45, 2.0, 21}, {0.29, 65, 2.1, 26}, {0.28, 75, 1.9, 29}};
    for (int i = 0; i < 3; ++i) {
      const std::string test = "test" + std::to_string(i + 1);
      db.insert(record("dwa", test, true, dwa[i]), currentMachine());
      db.insert(record("teb_ipopt", test, true, teb[i]), currentMachine());
    }
    db.insert(record("dwa", "test4", false, {0.1, 99, 0.2, 5}), currentMachine());
    db.insert(record("teb_ipopt", "test4", true, {0.3, 40, 2.0, 20}), currentMachine());
  }
  const ClaimResult& claim(const std::vector<ClaimResult>& all, const std::string& id) {
    for (const ClaimResult& c : all)
      if (c.id == id) return c;
    throw std::runtime_error("no claim " + id);
  }
  std::filesystem::path db_;
};

TEST_F(Claims, EachVerdictFollowsThePairedTests) {
  const std::vector<ClaimResult> all = paperClaims(readResults(db_), "dwa", {"teb_ipopt"});
  using V = ClaimResult::Verdict;
  const ClaimResult& clearance = claim(all, "clearance");
  EXPECT_EQ(clearance.ours_tests, 3);
  EXPECT_EQ(clearance.ours_holds, 3);
  EXPECT_NEAR(clearance.median, 0.08, 1e-12);
  EXPECT_EQ(clearance.verdict, V::kHolds);
  EXPECT_EQ(claim(all, "travel_time").ours_holds, 1);
  EXPECT_EQ(claim(all, "travel_time").verdict, V::kDoesNotHold);
  EXPECT_EQ(claim(all, "compute_time").ours_holds, 0);
  EXPECT_EQ(claim(all, "compute_time").verdict, V::kDoesNotHold);
  // Longer in two of three, but the differences (+1, +1, -1) straddle 0.
  EXPECT_EQ(claim(all, "path_length").ours_holds, 2);
  EXPECT_EQ(claim(all, "path_length").verdict, V::kMostly);
  const ClaimResult& flexibility = claim(all, "flexibility");
  EXPECT_EQ(flexibility.ours_tests, 1);
  EXPECT_EQ(flexibility.ours_holds, 1);
  EXPECT_EQ(flexibility.verdict, V::kHolds);
}

TEST_F(Claims, ThePapersShareIsCountedFromItsTables) {
  const std::vector<ClaimResult> all = paperClaims(readResults(db_), "dwa", {"teb_ipopt"});
  // 46 tests, DWA failed in 4 of them and TEB in none (Tables II-IV).
  EXPECT_EQ(claim(all, "clearance").paper_tests, 42);
  EXPECT_EQ(claim(all, "compute_time").paper_holds, 42);
  EXPECT_EQ(claim(all, "flexibility").paper_tests, 4);
  EXPECT_EQ(claim(all, "flexibility").paper_holds, 4);
}

TEST_F(Claims, AreWrittenIntoTheDatabase) {
  const std::vector<ClaimResult> all = paperClaims(readResults(db_), "dwa", {"teb_ipopt"});
  writeClaims(db_, all, "setup1");
  const auto rows = testing::queryRows(
      db_,
      "SELECT solver, metric, ours, verdict FROM claims WHERE metric IN ('d_o', 'C') "
      "ORDER BY position");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], "teb_ipopt|d_o|3/3 (100 %)|holds");
  EXPECT_EQ(rows[1], "teb_ipopt|C|0/3 (0 %)|does not hold");
  EXPECT_NE(claimsMarkdown(all).find("| teb_ipopt | TEB plans faster"), std::string::npos);
}

}  // namespace
}  // namespace mrpb
