#include "mrpb/ompl_export.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string_view>

#include "mrpb/episode.hpp"
#include "mrpb/error.hpp"
#include "mrpb/results_db.hpp"
#include "mrpb/version.hpp"

namespace mrpb {

namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kOutcomeCount = static_cast<int>(Outcome::kHang) + 1;

// NULL reals (non-finite values) read as NaN.
double realOrNaN(const SqliteStatement& s, int column) {
  return s.isNull(column) ? kNaN : s.real(column);
}

struct Episode {
  std::int64_t id = 0;
  std::string suite, planner_id, planner_version, config_id, params_json;
  std::string scenario, scenario_file, family, test;
  std::int64_t seed = 0;
  int status = 0;        // index of the outcome in the status enum
  double paper[7] = {};  // d_o, p_o, T, C (s), f_ps, f_vs, S; NaN where NULL
  double time_limit = kNaN, wall_time = kNaN;
  std::string started, mrpb_version, git_revision, hostname, cpu_model;
  std::int64_t cores = 0;
};

int outcomeIndex(const std::string& name, const fs::path& file, const std::string& key) {
  try {
    return static_cast<int>(outcomeFromName(name));
  } catch (const Error&) {
    throw Error(file.string() + ": episode " + key + ": unknown outcome '" + name + "'");
  }
}

std::vector<Episode> readEpisodes(SqliteDb& db, const std::string& suite) {
  const fs::path& file = db.file();
  SqliteStatement q = db.prepare(
      "SELECT id, key, suite, planner_id, planner_version, config_id, params_json, scenario,"
      " scenario_file, family, test, seed, outcome, d_o, p_o, T, C, f_ps, f_vs, S, time_limit,"
      " wall_time, started, mrpb_version, git_revision, hostname, cpu_model, cores"
      " FROM episodes WHERE ?1 = '' OR suite = ?1");
  q.bind(1, suite);
  std::vector<Episode> out;
  while (q.step()) {
    Episode e;
    e.id = q.int64(0);
    std::string* texts[] = {&e.suite,         &e.planner_id,  &e.planner_version,
                            &e.config_id,     &e.params_json, &e.scenario,
                            &e.scenario_file, &e.family,      &e.test};
    for (int i = 0; i < 9; ++i) *texts[i] = q.text(2 + i);
    e.seed = q.int64(11);
    e.status = outcomeIndex(q.text(12), file, q.text(1));
    for (int i = 0; i < 7; ++i) e.paper[i] = realOrNaN(q, 13 + i);
    e.time_limit = realOrNaN(q, 20);
    e.wall_time = realOrNaN(q, 21);
    std::string* meta[] = {&e.started, &e.mrpb_version, &e.git_revision, &e.hostname, &e.cpu_model};
    for (int i = 0; i < 5; ++i) *meta[i] = q.text(22 + i);
    e.cores = q.int64(27);
    out.push_back(std::move(e));
  }
  return out;
}

// "test2" before "test10": digit runs compare as numbers.
bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) &&
        std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
      const std::string da = a.substr(i, ie - i), db = b.substr(j, je - j);
      if (da.size() != db.size()) return da.size() < db.size();
      if (da != db) return da < db;
      i = ie, j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i, ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

// The OMPL parser splits on spaces and uses names as SQL identifiers and file names.
std::string token(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c)) &&
        std::string_view("_-.,").find(c) == std::string_view::npos)
      c = '_';
  return out.empty() ? "_" : out;
}

// Shortest text that reads back to the same double; empty for NaN and infinities, which the
// OMPL parser stores as NULL.
std::string num(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

std::string joined(const std::set<std::string>& items, const char* sep) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

// A planner is named by its id alone unless the export holds several parameter sets of it.
// The parser reads the name as the whole line, so it needs no escaping.
std::map<std::string, std::string> plannerLabels(const std::vector<Episode>& episodes) {
  std::map<std::string, std::set<std::string>> configs;
  for (const Episode& e : episodes) configs[e.planner_id].insert(e.config_id);
  std::map<std::string, std::string> labels;  // planner_id/config_id -> label
  for (const Episode& e : episodes)
    labels[e.planner_id + "/" + e.config_id] =
        configs[e.planner_id].size() > 1 ? e.planner_id + "@" + e.config_id : e.planner_id;
  return labels;
}

std::string statusEnum() {
  std::string line = "status";
  for (int i = 0; i < kOutcomeCount; ++i) {
    std::string name(outcomeName(static_cast<Outcome>(i)));
    std::replace(name.begin(), name.end(), '_', ' ');
    line += "|" + name;
  }
  return line;
}

// Everything of one scenario, planners in label order, runs in test and seed order.
struct Experiment {
  std::string name;
  std::vector<std::string> tests;  // natural order; a run's "test" is its 1-based index here
  std::map<std::string, std::vector<const Episode*>> planners;  // label -> runs
};

int testIndex(const Experiment& x, const std::string& test) {
  return static_cast<int>(std::find(x.tests.begin(), x.tests.end(), test) - x.tests.begin()) + 1;
}

std::vector<Experiment> experiments(const std::vector<Episode>& episodes) {
  const auto labels = plannerLabels(episodes);
  std::map<std::string, Experiment> by_scenario;
  for (const Episode& e : episodes) {
    Experiment& x = by_scenario[e.scenario];
    x.name = e.scenario;
    if (std::find(x.tests.begin(), x.tests.end(), e.test) == x.tests.end())
      x.tests.push_back(e.test);
    x.planners[labels.at(e.planner_id + "/" + e.config_id)].push_back(&e);
  }
  std::vector<Experiment> out;
  for (auto& entry : by_scenario) {
    Experiment& x = entry.second;  // not a structured binding: clang 14 cannot capture one
    std::sort(x.tests.begin(), x.tests.end(), naturalLess);
    for (auto& [label, runs] : x.planners)
      std::sort(runs.begin(), runs.end(), [&x](const Episode* a, const Episode* b) {
        const int ta = testIndex(x, a->test), tb = testIndex(x, b->test);
        return ta != tb ? ta < tb : a->seed < b->seed;
      });
    out.push_back(std::move(x));
  }
  return out;
}

template <typename F>
std::set<std::string> collect(const Experiment& x, F field) {
  std::set<std::string> out;
  for (const auto& [label, runs] : x.planners)
    for (const Episode* e : runs) out.insert(field(*e));
  return out;
}

void writeHeader(std::ostream& out, const Experiment& x) {
  const auto families = collect(x, [](const Episode& e) { return e.family; });
  const auto files = collect(x, [](const Episode& e) { return e.scenario_file; });
  const auto suites = collect(x, [](const Episode& e) { return e.suite; });
  const auto versions =
      collect(x, [](const Episode& e) { return e.mrpb_version + " (git " + e.git_revision + ")"; });
  out << "mrpb version " << version() << "\n"
      << "Experiment " << token(x.name) << "\n"
      << "3 experiment properties\n"
      << "family TEXT = " << joined(families, ",") << "\n"
      << "scenario_file TEXT = " << joined(files, ",") << "\n"
      << "suite TEXT = " << joined(suites, ",") << "\n"
      << "Running on "
      << token(joined(collect(x, [](const Episode& e) { return e.hostname; }), ",")) << "\n"
      << "Starting at " << *collect(x, [](const Episode& e) { return e.started; }).begin() << "\n";
  out << "<<<|\nmrpb closed-loop episodes of scenario " << x.name << " (" << joined(families, ", ")
      << ")\n"
      << "scenario file: " << joined(files, ", ") << "\nsuite: " << joined(suites, ", ")
      << "\nrun by mrpb " << joined(versions, ", ") << "\n";
  for (std::size_t i = 0; i < x.tests.size(); ++i)
    out << "test " << i + 1 << " = " << x.tests[i] << "\n";
  out << "run properties: time = T (s, simulated travel time), d_o (m), p_o (%), C (ms, mean "
         "plan() time),"
         " f_ps (m^2), f_vs (m/s^2), S (m), time_limit (s), wall_time (s)\n"
         "progress properties, one per plan() call: time = t (s, simulated), d (m, clearance),"
         " c (s, plan() time), v (m/s)\n|>>>\n";
  out << "<<<|\n";
  for (const auto& cpu : collect(x, [](const Episode& e) {
         return e.hostname + ": " + e.cpu_model + ", " + std::to_string(e.cores) +
                " hardware threads";
       }))
    out << cpu << "\n";
  out << "|>>>\n";
}

void writeLimits(std::ostream& out, const Experiment& x) {
  double limit = 0.0, total = 0.0;
  std::set<std::size_t> run_counts;
  std::set<std::int64_t> seeds;
  for (const auto& [label, runs] : x.planners) {
    run_counts.insert(runs.size());
    for (const Episode* e : runs) {
      if (std::isfinite(e->time_limit)) limit = std::max(limit, e->time_limit);
      if (std::isfinite(e->wall_time)) total += e->wall_time;
      seeds.insert(e->seed);
    }
  }
  std::string seed_list;
  for (auto s : seeds) seed_list += (seed_list.empty() ? "" : ",") + std::to_string(s);
  out << seed_list << " is the random seed\n" << num(limit) << " seconds per run\n-1 MB per run\n";
  if (run_counts.size() == 1) out << *run_counts.begin() << " runs per planner\n";
  out << num(total) << " seconds spent to collect the data\n1 enum types\n" << statusEnum() << "\n";
}

void writeCommon(std::ostream& out, const Episode& e) {
  const auto params =
      nlohmann::json::parse(e.params_json).get<std::map<std::string, std::string>>();
  out << params.size() + 3 << " common properties\nplanner_id = " << e.planner_id
      << "\nplanner_version = " << e.planner_version << "\nconfig_id = " << e.config_id << "\n";
  for (const auto& [k, v] : params) out << k << " = " << v << "\n";
}

constexpr const char* kRunProperties[] = {
    "time REAL",    "solved BOOLEAN",  "status ENUM",   "d_o REAL", "p_o REAL",
    "C REAL",       "f_ps REAL",       "f_vs REAL",     "S REAL",   "seed INTEGER",
    "test INTEGER", "time_limit REAL", "wall_time REAL"};

void writeRun(std::ostream& out, const Experiment& x, const Episode& e) {
  const double* m = e.paper;  // d_o, p_o, T, C, f_ps, f_vs, S
  const std::string values[] = {num(m[2]),
                                e.status == static_cast<int>(Outcome::kSuccess) ? "1" : "0",
                                std::to_string(e.status),
                                num(m[0]),
                                num(m[1]),
                                num(m[3] * 1000.0),
                                num(m[4]),
                                num(m[5]),
                                num(m[6]),
                                std::to_string(e.seed),
                                std::to_string(testIndex(x, e.test)),
                                num(e.time_limit),
                                num(e.wall_time)};
  // Every value ends in "; ": the parser splits on "; " and drops the last piece.
  for (const auto& v : values) out << v << "; ";
  out << "\n";
}

void writeProgress(std::ostream& out, SqliteStatement& calls, const Episode& e) {
  calls.reset();
  calls.bind(1, e.id);
  while (calls.step()) {
    for (int i = 0; i < 4; ++i) out << num(realOrNaN(calls, i)) << ",";
    out << ";";
  }
  out << "\n";
}

void writePlanner(std::ostream& out, const Experiment& x, const std::string& label,
                  const std::vector<const Episode*>& runs, SqliteStatement& calls) {
  out << label << "\n";
  writeCommon(out, *runs.front());
  out << std::size(kRunProperties) << " properties for each run\n";
  for (const char* p : kRunProperties) out << p << "\n";
  out << runs.size() << " runs\n";
  for (const Episode* e : runs) writeRun(out, x, *e);
  out << "4 progress properties for each run\ntime REAL\nd REAL\nc REAL\nv REAL\n"
      << runs.size() << " runs\n";
  for (const Episode* e : runs) writeProgress(out, calls, *e);
  out << ".\n";
}

void writeExperiment(std::ostream& out, const Experiment& x, SqliteStatement& calls) {
  writeHeader(out, x);
  writeLimits(out, x);
  out << x.planners.size() << " planners\n";
  for (const auto& [label, runs] : x.planners) writePlanner(out, x, label, runs, calls);
}

}  // namespace

std::vector<fs::path> exportOmpl(const fs::path& db_file, const fs::path& out_dir,
                                 const OmplExportDef& def) {
  if (!fs::is_regular_file(db_file)) throw Error(db_file.string() + ": no such results database");
  return readingResults(db_file, [&](SqliteDb& db) {
    const std::vector<Episode> episodes = readEpisodes(db, def.suite);
    if (episodes.empty())
      throw Error(db_file.string() + ": no episodes" +
                  (def.suite.empty() ? "" : " of suite '" + def.suite + "'"));
    SqliteStatement calls =
        db.prepare("SELECT t, d, c, v FROM calls WHERE episode_id = ? ORDER BY i");
    fs::create_directories(out_dir);
    std::vector<fs::path> files;
    for (const Experiment& x : experiments(episodes)) {
      const fs::path file = out_dir / (token(x.name) + ".log");
      if (std::find(files.begin(), files.end(), file) != files.end())
        throw Error(db_file.string() + ": two scenarios would both be written to " + file.string());
      files.push_back(file);
      std::ofstream out(files.back(), std::ios::binary);
      writeExperiment(out, x, calls);
      if (!out.flush()) throw Error(files.back().string() + ": cannot write");
    }
    return files;
  });
}

}  // namespace mrpb
