// `mrpb report`: the paper's tables and plots from a results database. The statistics
// (analysis.json) are computed here and the maps of the scenarios exported, so that
// scripts/report.py only renders: tables, CSV, plots and index.html.
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "commands.hpp"
#include "mrpb/analysis.hpp"
#include "mrpb/error.hpp"
#include "mrpb/input_limits.hpp"
#include "mrpb/map_io.hpp"
#include "mrpb/results_db.hpp"
#include "mrpb/scenario.hpp"

namespace mrpb::cli {

namespace {

std::set<std::string> scenarioFiles(const std::string& db_file) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(db_file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    throw Error(db_file + ": cannot open results database");
  }
  std::set<std::string> files;
  sqlite3_stmt* s = nullptr;
  int rc = sqlite3_prepare_v2(db, "SELECT DISTINCT scenario_file FROM episodes", -1, &s, nullptr);
  while (rc == SQLITE_OK && (rc = sqlite3_step(s)) == SQLITE_ROW) {
    const auto* file = sqlite3_column_text(s, 0);
    if (file != nullptr) files.emplace(reinterpret_cast<const char*>(file));
    rc = SQLITE_OK;
  }
  sqlite3_finalize(s);
  if (rc == SQLITE_DONE) {
    sqlite3_close(db);
    return files;
  }
  std::unique_ptr<sqlite3, decltype(&sqlite3_close)> closer(db, &sqlite3_close);
  throwReadError(db, db_file);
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
  cmd->callback([db, out, no_plots, objectives, bench_json] {
    writeReport({*db, *out, !*no_plots, *objectives, *bench_json});
  });
}

void writeReport(const ReportDef& def) {
  const std::filesystem::path maps = std::filesystem::path(def.out) / "maps";
  const std::filesystem::path analysis = std::filesystem::path(def.out) / "analysis.json";
  exportMaps(scenarioFiles(def.db), maps);
  writeAnalysisJson(def.db, analysis);
  std::vector<std::string> args = {python(),      reportScript(), def.db,
                                   "--out",       def.out,        "--maps",
                                   maps.string(), "--analysis",   analysis.string()};
  if (!def.plots) args.push_back("--no-plots");
  args.insert(args.end(), {"--objectives", def.objectives});
  if (!def.bench_json.empty()) args.insert(args.end(), {"--bench-json", def.bench_json});
  if (runScript(args) != 0) throw Error("report.py failed for " + def.db);
  std::printf("report: %s\n", (std::filesystem::absolute(def.out) / "index.html").c_str());
}

}  // namespace mrpb::cli
