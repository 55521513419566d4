// `mrpb sweep` end to end on a small corridor: a 2 x 2 DWA grid on two tests is killed midway
// and resumed with nothing lost or repeated; the report holds the front and the sensitivity
// plots; the best configuration's exported parameter file reruns to the same metrics.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "mrpb/sqlite_db.hpp"
#include "test_scenes.hpp"

namespace {

const char* const kGrid[] = {"--grid", "max_vel_x=0.3,0.5", "--grid", "sim_time=1.0,1.7"};

// The first column of the first row of a query, read by `read` (`fallback` when there is none).
template <class T, class Read>
T query(const std::filesystem::path& db, const std::string& sql, T fallback, Read read) {
  try {  // the fallback until the sweep has created the file and its tables
    mrpb::SqliteDb h(db, mrpb::SqliteDb::Mode::kReadOnly, 2000);
    mrpb::SqliteStatement s = h.prepare(sql);
    if (s.step() && !s.isNull(0)) return read(s);
  } catch (const mrpb::SqliteError&) {
  }
  return fallback;
}

int count(const std::filesystem::path& db, const std::string& sql) {
  return query(db, sql, 0, [](const mrpb::SqliteStatement& s) { return s.integer(0); });
}

double real(const std::filesystem::path& db, const std::string& sql) {
  return query(db, sql, -1.0, [](const mrpb::SqliteStatement& s) { return s.real(0); });
}

std::string text(const std::filesystem::path& db, const std::string& sql) {
  return query(db, sql, std::string(), [](const mrpb::SqliteStatement& s) { return s.text(0); });
}

// Runs `mrpb ARGS > log` in its own process group, so the test can kill it with its workers.
pid_t start(std::vector<std::string> args, const std::filesystem::path& log) {
  args.insert(args.begin(), MRPB_CLI);
  pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    if (!freopen(log.c_str(), "w", stdout)) _exit(126);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(MRPB_CLI, argv.data());
    _exit(127);
  }
  setpgid(pid, pid);
  return pid;
}

int finish(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

std::string slurp(const std::filesystem::path& file) {
  std::ifstream f(file);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::vector<std::string> sweepArgs(const std::filesystem::path& scenario,
                                   const std::filesystem::path& db) {
  std::vector<std::string> a = {"sweep", "--planner", "dwa",    "--scenarios", scenario.string(),
                                "--db",  db.string(), "--jobs", "2",           "--quiet"};
  a.insert(a.end(), std::begin(kGrid), std::end(kGrid));
  return a;
}

// The config id in the "best configuration per objective" table's row for `objective`.
std::string bestConfig(const std::filesystem::path& report, const std::string& objective) {
  std::istringstream md(slurp(report / "tables" / "sweep_dwa.md"));
  bool in_best = false;
  for (std::string line; std::getline(md, line);) {
    if (line.find("best configuration per objective") != std::string::npos) in_best = true;
    if (in_best && line.rfind("| " + objective + " | ", 0) == 0) {
      auto from = objective.size() + 5;
      return line.substr(from, line.find(' ', from) - from);
    }
  }
  return "";
}

TEST(Sweep, KilledSweepResumesAndItsBestConfigurationReruns) {
  const auto dir = mrpb::testing::freshDir("sweep");
  const auto scenario = mrpb::testing::writeCorridorScenario(dir, 2);
  const auto db = dir / "sweep.db";

  pid_t pid = start(sweepArgs(scenario, db), dir / "first.log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (count(db, "SELECT COUNT(*) FROM episodes") < 2 &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(-pid, SIGKILL);
  finish(pid);
  const int before = count(db, "SELECT COUNT(*) FROM episodes");
  ASSERT_GE(before, 2);
  ASSERT_LT(before, 8) << "the sweep finished before it could be killed";

  ASSERT_EQ(finish(start(sweepArgs(scenario, db), dir / "second.log")), 0)
      << slurp(dir / "second.log");
  const std::string second = slurp(dir / "second.log");
  EXPECT_NE(second.find("4 configurations"), std::string::npos) << second;
  EXPECT_NE(
      second.find(std::to_string(before) + " already done, " + std::to_string(8 - before) + " run"),
      std::string::npos)
      << second;
  EXPECT_EQ(count(db, "SELECT COUNT(*) FROM episodes"), 8);
  EXPECT_EQ(count(db, "SELECT COUNT(DISTINCT key) FROM episodes"), 8);
  EXPECT_EQ(count(db, "SELECT COUNT(DISTINCT config_id) FROM episodes"), 4);
  EXPECT_EQ(count(db,
                  "SELECT COUNT(*) FROM (SELECT config_id FROM episodes GROUP BY config_id HAVING "
                  "COUNT(*) = 2)"),
            4);

  const auto report = dir / "report";
  ASSERT_EQ(finish(start({"report", db.string(), "--out", report.string()}, dir / "report.log")),
            0);
  for (const char* png :
       {"sweep_dwa_front.png", "sweep_dwa_max_vel_x.png", "sweep_dwa_sim_time.png"})
    EXPECT_TRUE(std::filesystem::exists(report / "plots" / png)) << png;
  EXPECT_NE(slurp(report / "index.html").find("Pareto front"), std::string::npos);

  const std::string best = bestConfig(report, "T");
  ASSERT_EQ(best.size(), 12u) << slurp(report / "tables" / "sweep_dwa.md");
  const auto params = report / "params" / ("dwa@" + best + ".yaml");
  const auto run = dir / "rerun";
  ASSERT_EQ(finish(start({"run", "--planner", "dwa", "--scenario", scenario.string(), "--test",
                          "test1", "--params", params.string(), "--out", run.string()},
                         dir / "run.log")),
            0)
      << slurp(dir / "run.log");
  const auto summary = nlohmann::json::parse(slurp(run / "summary.json"));
  const std::string where = " FROM episodes WHERE config_id = '" + best + "' AND test = 'test1'";
  EXPECT_EQ(summary["outcome"], text(db, "SELECT outcome" + where));
  for (const char* m : {"T", "p_o", "d_o", "S", "f_ps", "f_vs"})
    EXPECT_EQ(summary["metrics"][m].get<double>(), real(db, std::string("SELECT ") + m + where))
        << m;
}

}  // namespace
