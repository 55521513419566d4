// `mrpb report --viewers`: every episode of the database has a row in the report's Episodes
// table, and the row links to its replay viewer (a page under the report folder, linked
// relatively, so the folder can be moved) or gives the `mrpb view` command; a page that cannot be
// made (the plugin is gone) is said in its row and the rest of the report is written.
// report.py refuses a viewers.json that does not belong to the database.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "mrpb/suite.hpp"
#include "process.hpp"
#include "report_check_internal.hpp"
#include "sqlite_rows.hpp"
#include "test_scenes.hpp"

namespace {

namespace fs = std::filesystem;
using mrpb::testing::readWholeFile;
using mrpb::testing::runProcess;

struct DbEpisode {
  std::string id, key, outcome;
};

// pure_pursuit_c (succeeds) and test_nan (fails at its first call, an invalid command) on the
// corridor; test_nan's library is a copy in the test's folder (found by the reports through
// MRPB_PLUGIN_PATH), so that a test can take it away.
class ReportViewers : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = mrpb::testing::freshDir("report-viewers");
    fs::create_directories(dir_ / "plugins");
    fs::copy_file(fs::path(MRPB_TEST_PLUGIN_DIR) / "libtest_nan.so",
                  dir_ / "plugins/libtest_nan.so");
    runSuiteInto(dir_ / "results.db", false);
  }
  void runSuiteInto(const fs::path& db, bool frames, std::vector<std::uint64_t> seeds = {1}) {
    db_ = db;
    mrpb::SuiteDef def;
    def.frames = frames;
    def.seeds = seeds;
    def.scenarios = {mrpb::testing::writeCorridorScenario(dir_)};
    def.planners = {{"pure_pursuit_c", {}}, {"test_nan", {}}};
    def.plugin_files = {dir_ / "plugins/libtest_nan.so"};
    def.db = db;
    def.jobs = 2;
    def.progress = false;
    ASSERT_EQ(mrpb::runSuite(def).ran, 2 * static_cast<int>(seeds.size()));
  }

  fs::path db() const { return db_; }
  std::vector<DbEpisode> episodes() const {
    std::vector<DbEpisode> out;
    for (const std::string& row :
         mrpb::testing::queryRows(db(), "SELECT id, key, outcome FROM episodes ORDER BY id")) {
      const auto a = row.find('|'), b = row.rfind('|');
      out.push_back({row.substr(0, a), row.substr(a + 1, b - a - 1), row.substr(b + 1)});
    }
    return out;
  }
  mrpb::testing::ProcessResult report(const fs::path& out,
                                      std::vector<std::string> extra = {}) const {
    std::vector<std::string> argv = {MRPB_CLI, "report",     db().string(),
                                     "--out",  out.string(), "--no-plots"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return runProcess(argv, dir_, {"MRPB_PLUGIN_PATH=" + (dir_ / "plugins").string()});
  }
  // The Episodes table's viewer cell of each episode, by row id (one row per id, checked).
  static std::map<std::string, std::string> viewerCells(const fs::path& out) {
    const auto t = mrpb::testing::report::readMarkdownTable(out / "tables/episodes.md");
    EXPECT_EQ(t.header.front(), "id");
    EXPECT_EQ(t.header.back(), "viewer");
    std::map<std::string, std::string> cells;
    for (const auto& row : t.body) {
      EXPECT_TRUE(cells.emplace(row.front(), row.back()).second) << "two rows of " << row.front();
    }
    return cells;
  }
  // Every href of index.html, relative, and naming a file that exists under `out`.
  static std::set<std::string> checkedLinks(const fs::path& out) {
    const std::string index = readWholeFile(out / "index.html");
    std::set<std::string> links;
    const std::regex href("href='([^']*)'");
    for (auto it = std::sregex_iterator(index.begin(), index.end(), href);
         it != std::sregex_iterator(); ++it) {
      const std::string link = (*it)[1];
      if (link.starts_with("#")) continue;
      EXPECT_FALSE(link.starts_with("/") || link.find(':') != std::string::npos ||
                   link.find("..") != std::string::npos)
          << link << " is not a link within the report folder";
      EXPECT_TRUE(fs::is_regular_file(out / link)) << link << " does not exist under " << out;
      links.insert(link);
    }
    return links;
  }
  fs::path dir_, db_;
};

TEST_F(ReportViewers, ByDefaultFailedEpisodesGetAPageAndTheOthersTheCommand) {
  const fs::path out = dir_ / "report-default";
  const auto r = report(out);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto cells = viewerCells(out);
  const auto links = checkedLinks(out);
  int pages = 0;
  for (const DbEpisode& e : episodes()) {
    ASSERT_TRUE(cells.contains(e.id)) << "no row for episode " << e.key;
    const std::string page = "episodes/" + e.id + ".html";
    if (e.outcome == "success") {
      EXPECT_EQ(cells.at(e.id), "mrpb view " + db().string() + " --episode " + e.key);
      EXPECT_FALSE(fs::exists(out / page));
    } else {
      ++pages;
      EXPECT_EQ(cells.at(e.id), page);
      EXPECT_TRUE(links.contains(page)) << page << " is not linked from index.html";
      EXPECT_EQ(readWholeFile(out / page).substr(0, 15), "<!DOCTYPE html>");
    }
  }
  EXPECT_EQ(pages, 1);
  EXPECT_EQ(cells.size(), 2u);
}

TEST_F(ReportViewers, AllGivesEveryEpisodeAPageAndTheFolderCanBeMoved) {
  const fs::path out = dir_ / "report-all";
  const auto r = report(out, {"--viewers", "all"});
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("viewers: 2 pages"), std::string::npos) << r.out;
  const fs::path moved = dir_ / "elsewhere/report";
  fs::create_directories(moved.parent_path());
  fs::rename(out, moved);
  const auto cells = viewerCells(moved);
  const auto links = checkedLinks(moved);
  for (const DbEpisode& e : episodes()) {
    const std::string page = "episodes/" + e.id + ".html";
    EXPECT_EQ(cells.at(e.id), page);
    EXPECT_TRUE(links.contains(page)) << page;
  }
}

// A cap on the pages takes them in turn from each planner configuration, so that a large suite's
// report shows every planner; the other rows give the command, and the report says so.
TEST_F(ReportViewers, MaxViewersTakesPagesInTurnFromEachPlanner) {
  runSuiteInto(dir_ / "seeds.db", false, {1, 2, 3});
  const fs::path out = dir_ / "report-capped";
  const auto r = report(out, {"--viewers", "all", "--max-viewers", "2"});
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("viewers: 2 pages"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(4 more beyond --max-viewers 2)"), std::string::npos) << r.out;
  const auto cells = viewerCells(out);
  std::set<std::string> planners_with_pages;
  int commands = 0;
  for (const DbEpisode& e : episodes()) {
    if (cells.at(e.id) == "episodes/" + e.id + ".html") {
      planners_with_pages.insert(e.key.substr(0, e.key.find('/')));
    } else {
      EXPECT_EQ(cells.at(e.id), "mrpb view " + db().string() + " --episode " + e.key);
      ++commands;
    }
  }
  EXPECT_EQ(planners_with_pages, (std::set<std::string>{"pure_pursuit_c", "test_nan"}));
  EXPECT_EQ(commands, 4);
  EXPECT_NE(readWholeFile(out / "index.html").find("up to --max-viewers 2 (of 6"),
            std::string::npos);
  EXPECT_NE(report(out, {"--max-viewers", "-1"}).status, 0);
}

// From the frames `mrpb suite --frames` kept, the report's page is `mrpb view`'s, byte for byte
// (one implementation), and no episode is run again. (Pages of episodes run again differ in the
// compute time of each call.)
TEST_F(ReportViewers, FromStoredFramesTheReportsPageIsMrpbViewsPage) {
  runSuiteInto(dir_ / "framed.db", true);
  const fs::path out = dir_ / "report-framed";
  const auto r = report(out, {"--viewers", "all"});
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.err.find("again"), std::string::npos) << r.err;
  const std::string manifest = readWholeFile(out / "episodes/viewers.json");
  EXPECT_EQ(manifest.find("run again"), std::string::npos) << manifest;
  for (const DbEpisode& e : episodes()) {
    const auto v = runProcess({MRPB_CLI, "view", db().string(), "--episode", e.key, "--out",
                               (dir_ / "viewed.html").string()},
                              dir_);
    ASSERT_EQ(v.status, 0) << v.err;
    EXPECT_EQ(readWholeFile(dir_ / "viewed.html"),
              readWholeFile(out / ("episodes/" + e.id + ".html")))
        << e.key;
  }
}

TEST_F(ReportViewers, APageThatFailsIsSaidInItsRowAndTheReportIsWritten) {
  fs::remove(dir_ / "plugins/libtest_nan.so");  // test_nan's episode cannot run again
  const fs::path out = dir_ / "report-gone";
  const auto r = report(out, {"--viewers", "all"});
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("viewers: 1 pages"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 failed"), std::string::npos) << r.out;
  const auto cells = viewerCells(out);
  checkedLinks(out);
  for (const DbEpisode& e : episodes()) {
    if (e.outcome == "success") {
      EXPECT_EQ(cells.at(e.id), "episodes/" + e.id + ".html");
    } else {
      EXPECT_TRUE(cells.at(e.id).starts_with("no page: ")) << cells.at(e.id);
      EXPECT_NE(cells.at(e.id).find("test_nan"), std::string::npos) << cells.at(e.id);
      EXPECT_FALSE(fs::exists(out / ("episodes/" + e.id + ".html")));
    }
  }
  EXPECT_TRUE(fs::exists(out / "index.html"));
  EXPECT_TRUE(fs::exists(out / "tables/success.md"));
}

TEST_F(ReportViewers, BadViewersValueOrFileIsRefusedNamingIt) {
  const auto bad = report(dir_ / "report-bad", {"--viewers", "some"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--viewers"), std::string::npos) << bad.err;
  // report.py itself: a viewers.json of another database, or linking outside episodes/.
  const fs::path out = dir_ / "report-forged";
  ASSERT_EQ(report(out, {"--viewers", "none"}).status, 0);
  const std::string good = readWholeFile(out / "episodes/viewers.json");
  const DbEpisode e = episodes().front();
  for (const std::string& forged :
       {std::string(R"({"format": 1, "viewers": "all", "episodes": {")") + e.id +
            R"(": {"key": "another/key", "page": "episodes/)" + e.id + R"(.html"}}})",
        std::string(R"({"format": 1, "viewers": "all", "episodes": {")") + e.id +
            R"(": {"key": ")" + e.key + R"(", "page": "../../etc/x.html"}}})",
        std::string("{\"format\": 1, \"viewers\": \"all\""), std::string("[]")}) {
    std::ofstream(dir_ / "forged.json") << forged;
    const auto r =
        runProcess({"/usr/bin/python3", MRPB_REPORT_PY, db().string(), "--out", out.string(),
                    "--no-plots", "--viewers", (dir_ / "forged.json").string()},
                   dir_);
    EXPECT_NE(r.status, 0) << forged;
    EXPECT_NE(r.err.find("forged.json"), std::string::npos) << forged << "\n" << r.err;
  }
  EXPECT_NE(good.find("\"viewers\": \"none\""), std::string::npos) << good;
}

}  // namespace
