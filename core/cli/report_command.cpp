// `mrpb report`: the paper's tables and plots from a results database. The statistics
// (analysis.json) are computed here and the maps of the scenarios exported, so that
// scripts/report.py only renders: tables, CSV, plots and index.html. The viewer pages of the
// episodes it links to are written here, by `mrpb view`'s own code (docs/viewer.md).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../src/common/atomic_file.hpp"
#include "commands.hpp"
#include "limit_options.hpp"
#include "mrpb/analysis.hpp"
#include "mrpb/error.hpp"
#include "mrpb/input_limits.hpp"
#include "mrpb/map_io.hpp"
#include "mrpb/results_db.hpp"
#include "mrpb/scenario.hpp"

namespace mrpb::cli {

namespace {

namespace fs = std::filesystem;

// The rows of a one-statement query of text columns (NULL as "").
std::vector<std::vector<std::string>> queryText(const std::string& db_file, const char* sql) {
  return readingResults(db_file, [sql](SqliteDb& db) {
    std::vector<std::vector<std::string>> rows;
    SqliteStatement s = db.prepare(sql);
    while (s.step()) {
      auto& row = rows.emplace_back();
      for (int i = 0; i < s.columnCount(); ++i) row.push_back(s.text(i));
    }
    return rows;
  });
}

std::set<std::string> scenarioFiles(const std::string& db_file) {
  std::set<std::string> files;
  for (auto& row : queryText(db_file, "SELECT DISTINCT scenario_file FROM episodes"))
    if (!row[0].empty()) files.insert(row[0]);
  return files;
}

// The viewer pages of the episodes `def.viewers` asks for, as DIR/episodes/<id>.html, and
// DIR/episodes/viewers.json saying per episode (by row id) its page or why it has none. An
// episode whose page fails (its plugin is gone, its setup cannot be rebuilt) gets the reason,
// not a failed report.
void writeViewers(const ReportDef& def) {
  const fs::path dir = fs::path(def.out) / "episodes";
  fs::create_directories(dir);
  nlohmann::json pages = nlohmann::json::object();
  int written = 0, failed = 0;
  std::size_t chosen = 0, kept = 0;
  if (def.viewers != "none") {
    // In turn from each planner configuration, so that a cap leaves every one some pages.
    const std::string sql =
        std::string("SELECT id, key, outcome FROM episodes") +
        (def.viewers == "all" ? "" : " WHERE outcome != 'success'") +
        " ORDER BY ROW_NUMBER() OVER (PARTITION BY planner_id, config_id ORDER BY id), id";
    const auto rows = queryText(def.db, sql.c_str());
    chosen = rows.size();
    kept = def.max_viewers > 0 ? std::min<std::size_t>(chosen, def.max_viewers) : chosen;
    for (std::size_t n = 0; n < kept; ++n) {
      const auto& r = rows[n];
      const std::string page = "episodes/" + r[0] + ".html";
      std::fprintf(stderr, "viewer %zu/%zu: episode %s (%s)\n", n + 1, kept, r[1].c_str(),
                   r[2].c_str());
      try {
        const std::string source =
            writeStoredEpisodeViewer(def.db, r[1], fs::path(def.out) / page, def.limits);
        pages[r[0]] = {{"key", r[1]}, {"page", page}, {"source", source}};
        ++written;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "viewer of episode %s: %s\n", r[1].c_str(), e.what());
        pages[r[0]] = {{"key", r[1]}, {"error", e.what()}};
        ++failed;
      }
    }
  }
  // Pages of an earlier report into this folder that this one did not write would be stale:
  // removed (only <digits>.html, the names written here).
  for (const auto& f : fs::directory_iterator(dir)) {
    const std::string name = f.path().filename().string();
    const std::string id = name.substr(0, name.size() - std::min<std::size_t>(name.size(), 5));
    if (name.ends_with(".html") && !id.empty() &&
        id.find_first_not_of("0123456789") == std::string::npos &&
        !(pages.contains(id) && pages[id].contains("page")))
      fs::remove(f.path());
  }
  const nlohmann::json manifest = {{"format", 1},        {"viewers", def.viewers},
                                   {"chosen", chosen},   {"max_viewers", def.max_viewers},
                                   {"database", def.db}, {"episodes", pages}};
  writeFileAtomically(dir / "viewers.json", manifest.dump(1) + "\n");
  if (def.viewers != "none")
    std::printf("viewers: %d pages in %s%s%s\n", written, dir.c_str(),
                failed == 0 ? "" : (", " + std::to_string(failed) + " failed").c_str(),
                kept == chosen
                    ? ""
                    : (" (" + std::to_string(chosen - kept) + " more beyond --max-viewers " +
                       std::to_string(def.max_viewers) + ")")
                          .c_str());
}

// Each scenario's truth as <name>.pgm/.yaml plus <name>.json (resolution, origin) for plotting.
void exportMaps(const std::set<std::string>& files, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  for (const auto& f : files) {
    if (f.empty() || !std::filesystem::exists(f)) continue;
    const Scenario s = loadScenario(f);
    // loadScenario accepts plain names only; checked again here, where the name becomes a path.
    limits::requirePlainName(s.name, f + ": scenario name");
    saveMap(s.truth, dir / (s.name + ".yaml"), SaveMapDef{65, 25, s.name + ".pgm"});
    std::ofstream meta(dir / (s.name + ".json"));
    meta << "{\"resolution\": " << s.truth.info.resolution
         << ", \"origin_x\": " << s.truth.info.origin_x
         << ", \"origin_y\": " << s.truth.info.origin_y << "}\n";
  }
}

std::string reportScript() {
  if (const char* env = std::getenv("MRPB_SCRIPTS")) return std::string(env) + "/report.py";
  for (const char* dir : {MRPB_SOURCE_SCRIPTS_DIR, MRPB_INSTALL_SCRIPTS_DIR}) {
    std::filesystem::path p = std::filesystem::path(dir) / "report.py";
    if (std::filesystem::exists(p)) return p.string();
  }
  throw Error("report.py not found; set MRPB_SCRIPTS to mrpb's scripts folder");
}

// Debian's python3 has matplotlib; a user's own python3 on PATH may not.
std::string python() {
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

int runScript(const std::vector<std::string>& args) {
  std::fflush(nullptr);
  pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    std::perror(argv[0]);
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace

void addReportCommand(CLI::App& app) {
  auto db = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto no_plots = std::make_shared<bool>(false);
  auto objectives = std::make_shared<std::string>("success,T,p_o,C");
  auto bench_json = std::make_shared<std::string>();
  auto viewers = std::make_shared<std::string>("failed");
  auto max_viewers = std::make_shared<int>(ReportDef{}.max_viewers);
  auto limits = std::make_shared<LimitOptions>();
  auto* cmd = app.add_subcommand(
      "report", "Write the paper's tables, CSV, plots and an index.html from a results database");
  cmd->add_option("db", *db, "Results database")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", *out, "Report folder")->required();
  cmd->add_flag("--no-plots", *no_plots, "Tables and CSV only");
  cmd->add_option("--objectives", *objectives, "Metrics of a sweep's Pareto front")
      ->capture_default_str();
  cmd->add_option("--bench-json", *bench_json,
                  "Google Benchmark JSON of param_scaling, for its plot")
      ->check(CLI::ExistingFile);
  cmd->add_option("--viewers", *viewers,
                  "Episodes whose replay viewer the report writes and links (episodes/<id>.html): "
                  "all, failed (those that did not succeed), none; the others' rows give the "
                  "`mrpb view` command")
      ->check(CLI::IsMember({"all", "failed", "none"}))
      ->capture_default_str();
  cmd->add_option("--max-viewers", *max_viewers,
                  "At most this many viewer pages, taken in turn from each planner configuration "
                  "(0: no cap); the other rows give the `mrpb view` command")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  addLimitOptions(*cmd, *limits);
  cmd->callback([db, out, no_plots, objectives, bench_json, viewers, max_viewers, limits] {
    writeReport({*db, *out, !*no_plots, *objectives, *bench_json, *viewers, *max_viewers,
                 applyLimitOptions(*limits, 1)});
  });
}

void writeReport(const ReportDef& def) {
  const std::filesystem::path maps = std::filesystem::path(def.out) / "maps";
  const std::filesystem::path analysis = std::filesystem::path(def.out) / "analysis.json";
  exportMaps(scenarioFiles(def.db), maps);
  writeAnalysisJson(def.db, analysis);
  writeViewers(def);
  std::vector<std::string> args = {
      python(),
      reportScript(),
      def.db,
      "--out",
      def.out,
      "--maps",
      maps.string(),
      "--analysis",
      analysis.string(),
      "--viewers",
      (std::filesystem::path(def.out) / "episodes" / "viewers.json").string()};
  if (!def.plots) args.push_back("--no-plots");
  args.insert(args.end(), {"--objectives", def.objectives});
  if (!def.bench_json.empty()) args.insert(args.end(), {"--bench-json", def.bench_json});
  if (runScript(args) != 0) throw Error("report.py failed for " + def.db);
  std::printf("report: %s\n", (std::filesystem::absolute(def.out) / "index.html").c_str());
}

}  // namespace mrpb::cli
