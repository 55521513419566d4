// `mrpb reproduce` as a user runs it, on two MRPB scenarios (office02: static, office02_dynamic:
// pedestrians), to keep it short: it runs the suite, judges every claim for both TEBs from the
// database, writes claims.md and the report, and a second call resumes without running anything.
#include <gtest/gtest.h>

#include "mrpb/scenario_import.hpp"
#include "mrpb_test_data.hpp"
#include "process.hpp"
#include "sqlite_rows.hpp"
#include "test_scenes.hpp"

namespace {

namespace fs = std::filesystem;

TEST(Reproduce, JudgesEveryClaimFromTheDatabaseAndWritesTheReport) {
  MRPB_REQUIRE_DATA(data);
  const fs::path dir = mrpb::testing::freshDir("reproduce");
  fs::create_directories(dir / "scratch");
  const auto imported = mrpb::importMrpb(data, dir / "all").scenario_files;
  fs::create_directories(dir / "two");
  for (const auto& f : imported)
    if (f.stem() == "office02" || f.stem() == "office02_dynamic")
      fs::copy_file(f, dir / "two" / f.filename());
  const std::vector<std::string> args = {MRPB_CLI,      "reproduce",
                                         "--scenarios", (dir / "two").string(),
                                         "--db",        (dir / "r.db").string(),
                                         "--out",       (dir / "out").string(),
                                         "--jobs",      "2"};
  const auto r = mrpb::testing::runProcess(args, dir / "scratch");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("suite: 18 episodes"), std::string::npos) << r.out;
  // 8 claims for each of the two TEBs, every one with the paper's share and a verdict.
  EXPECT_EQ(mrpb::testing::queryRows(dir / "r.db", "SELECT COUNT(*) FROM claims"),
            std::vector<std::string>{"16"});
  EXPECT_EQ(mrpb::testing::queryRows(dir / "r.db",
                                     "SELECT COUNT(*) FROM claims WHERE paper LIKE '%/42 (%' AND "
                                     "verdict IN ('holds', 'does not hold', 'holds in most tests "
                                     "(median difference not significant)')"),
            std::vector<std::string>{"14"});
  EXPECT_EQ(mrpb::testing::queryRows(dir / "r.db", "SELECT DISTINCT preset FROM episodes"),
            std::vector<std::string>{"paper"});
  const std::string md = mrpb::testing::readWholeFile(dir / "out" / "claims.md");
  EXPECT_NE(md.find("| teb_nlopt | TEB keeps more clearance from obstacles | d_o | 33/42"),
            std::string::npos)
      << md;
  const std::string html = mrpb::testing::readWholeFile(dir / "out" / "report" / "index.html");
  EXPECT_NE(html.find("TEB reaches the goal sooner"), std::string::npos) << "the claims table";
  const auto again = mrpb::testing::runProcess(args, dir / "scratch");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find("18 already done, 0 run"), std::string::npos) << again.out;
}

}  // namespace
