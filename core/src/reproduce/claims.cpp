#include "mrpb/claims.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "mrpb/error.hpp"
#include "mrpb/paper_tables.hpp"
#include "mrpb/sqlite_db.hpp"

namespace mrpb {

namespace {

// Which way TEB differs from DWA when the claim holds.
enum class Teb { kHigher, kLower };

struct ClaimDef {
  const char* id;
  const char* statement;
  const char* metric;  // "success": the flexibility claim, judged on outcomes
  Teb teb;
  int paper_column;  // in PaperTest's arrays
};

// Section V of the paper, in its order: efficiency, safety and path length, flexibility; the
// smoothness claims are read off Tables II-IV, where TEB's f_ps and f_vs are in bold.
constexpr ClaimDef kClaims[] = {
    {"clearance", "TEB keeps more clearance from obstacles", "d_o", Teb::kHigher, 0},
    {"unsafe_time", "TEB spends less time within d_safe of obstacles", "p_o", Teb::kLower, 1},
    {"travel_time", "TEB reaches the goal sooner (motion efficiency +9.2 %)", "T", Teb::kLower, 2},
    {"compute_time", "TEB plans faster (8.94 times)", "C", Teb::kLower, 3},
    {"path_smoothness", "TEB's path is smoother", "f_ps", Teb::kLower, 4},
    {"velocity_smoothness", "TEB's velocity is smoother", "f_vs", Teb::kLower, 5},
    {"path_length", "TEB's path is longer (it keeps away from obstacles)", "S", Teb::kHigher, 6},
    {"flexibility", "DWA fails in maze-like and narrow passages where TEB succeeds", "success",
     Teb::kHigher, -1},
};

bool isFlexibility(const ClaimDef& c) { return c.paper_column < 0; }

bool tebAsClaimed(const ClaimDef& c, double teb, double dwa) {
  return c.teb == Teb::kHigher ? teb > dwa : teb < dwa;
}

// The paper's share: tests with both values where TEB differs as claimed; for flexibility,
// tests only DWA failed against tests only one of them failed.
void paperShare(const ClaimDef& c, ClaimResult& r) {
  for (const PaperTest& t : paperTables()) {
    if (isFlexibility(c)) {
      const bool dwa_ok = !std::isnan(t.dwa[0]), teb_ok = !std::isnan(t.teb[0]);
      if (dwa_ok == teb_ok) continue;
      ++r.paper_tests;
      r.paper_holds += teb_ok ? 1 : 0;
      continue;
    }
    const double dwa = t.dwa[c.paper_column], teb = t.teb[c.paper_column];
    if (std::isnan(dwa) || std::isnan(teb)) continue;
    ++r.paper_tests;
    r.paper_holds += tebAsClaimed(c, teb, dwa) ? 1 : 0;
  }
}

// Ours, for flexibility: per (scenario, test, seed) both ran, whether exactly one failed.
void oursFlexibility(const Results& results, const std::string& dwa, const std::string& teb,
                     ClaimResult& r) {
  using Key = std::tuple<std::string, std::string, std::uint64_t>;
  std::map<Key, std::pair<int, int>> ok;  // -1 not run, 0 failed, 1 succeeded
  for (const EpisodeRow& e : results.episodes) {
    if (e.label != dwa && e.label != teb) continue;
    auto& cell = ok.try_emplace({e.scenario, e.test, e.seed}, -1, -1).first->second;
    (e.label == dwa ? cell.first : cell.second) = e.succeeded() ? 1 : 0;
  }
  for (const auto& [key, cell] : ok) {
    if (cell.first < 0 || cell.second < 0 || cell.first == cell.second) continue;
    ++r.ours_tests;
    r.ours_holds += cell.second;
  }
}

const MetricSpec* specOf(const Results& results, const std::string& name) {
  for (const MetricSpec& m : results.metrics)
    if (m.name == name) return &m;
  return nullptr;
}

ClaimResult judge(const ClaimDef& c, const Results& results, const std::string& dwa,
                  const std::string& teb) {
  ClaimResult r;
  r.solver = teb;
  r.id = c.id;
  r.statement = c.statement;
  r.metric = c.metric;
  paperShare(c, r);
  if (isFlexibility(c)) {
    oursFlexibility(results, dwa, teb, r);
  } else if (const MetricSpec* spec = specOf(results, c.metric)) {
    const PairedStat s = pairedStat(results.episodes, teb, dwa, *spec);
    const bool same_way = (c.teb == Teb::kLower) == (spec->better == Better::kLower);
    r.ours_tests = static_cast<int>(s.n);
    r.ours_holds = same_way ? s.wins : s.losses;
    r.median = s.median;
    r.ci = s.ci;
  } else {
    throw Error("claims: the database has no metric '" + std::string(c.metric) + "'");
  }
  const bool most = 2 * r.ours_holds > r.ours_tests;
  const bool clear_side =
      isFlexibility(c) || (c.teb == Teb::kHigher ? r.ci.lo > 0.0 : r.ci.hi < 0.0);
  r.verdict = !most        ? ClaimResult::Verdict::kDoesNotHold
              : clear_side ? ClaimResult::Verdict::kHolds
                           : ClaimResult::Verdict::kMostly;
  return r;
}

std::string share(int holds, int tests) {
  if (tests == 0) return "- (no test)";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%d/%d (%.0f %%)", holds, tests, 100.0 * holds / tests);
  return buf;
}

std::string number(double v) {
  if (std::isnan(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string interval(const Interval& ci) {
  if (std::isnan(ci.lo)) return "-";
  return "[" + number(ci.lo) + ", " + number(ci.hi) + "]";
}

}  // namespace

const char* verdictText(ClaimResult::Verdict v) {
  switch (v) {
    case ClaimResult::Verdict::kHolds:
      return "holds";
    case ClaimResult::Verdict::kMostly:
      return "holds in most tests (median difference not significant)";
    case ClaimResult::Verdict::kDoesNotHold:
      break;
  }
  return "does not hold";
}

std::vector<ClaimResult> paperClaims(const Results& results, const std::string& dwa,
                                     const std::vector<std::string>& tebs) {
  std::vector<ClaimResult> out;
  for (const std::string& teb : tebs)
    for (const ClaimDef& c : kClaims) out.push_back(judge(c, results, dwa, teb));
  return out;
}

void writeClaims(const std::filesystem::path& file, const std::vector<ClaimResult>& claims,
                 const std::string& setup_id) {
  SqliteDb db(file, SqliteDb::Mode::kReadWrite);
  SqliteTransaction t(db);
  db.exec(
      "DROP TABLE IF EXISTS claims; CREATE TABLE claims ("
      "position INTEGER PRIMARY KEY, setup TEXT, solver TEXT, claim TEXT, metric TEXT,"
      " paper TEXT, ours TEXT, \"median TEB - DWA\" TEXT, \"95 % CI\" TEXT, verdict TEXT)");
  SqliteStatement s = db.prepare("INSERT INTO claims VALUES (?,?,?,?,?,?,?,?,?,?)");
  int position = 0;
  for (const ClaimResult& c : claims) {
    const std::string texts[] = {setup_id,
                                 c.solver,
                                 c.statement,
                                 c.metric,
                                 share(c.paper_holds, c.paper_tests),
                                 share(c.ours_holds, c.ours_tests),
                                 number(c.median),
                                 interval(c.ci),
                                 verdictText(c.verdict)};
    s.bind(1, position++);
    for (int k = 0; k < 9; ++k) s.bind(k + 2, texts[k]);
    s.run();
  }
  t.commit();
}

std::string claimsMarkdown(const std::vector<ClaimResult>& claims) {
  std::string out =
      "| solver | claim | metric | paper (Tables II-IV) | ours, paired | median TEB - DWA | 95 % "
      "CI "
      "| verdict |\n|---|---|---|---|---|---|---|---|\n";
  for (const ClaimResult& c : claims) {
    out += "| " + c.solver + " | " + c.statement + " | " + c.metric + " | " +
           share(c.paper_holds, c.paper_tests) + " | " + share(c.ours_holds, c.ours_tests) + " | " +
           number(c.median) + " | " + interval(c.ci) + " | " +
           (c.verdict == ClaimResult::Verdict::kDoesNotHold ? std::string("**does not hold**")
                                                            : verdictText(c.verdict)) +
           " |\n";
  }
  return out;
}

}  // namespace mrpb
