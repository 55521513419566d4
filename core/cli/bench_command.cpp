// `mrpb bench`: plan() timed on each planner's own recorded closed-loop calls, with Google
// Benchmark (docs/bench.md). Any --benchmark_* flag goes to Google Benchmark.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "limit_options.hpp"
#include "mrpb/bench_runner.hpp"
#include "mrpb/error.hpp"
#include "mrpb/plugin_catalog.hpp"
#include "mrpb/preset.hpp"
#include "mrpb/scenario.hpp"
#include "planner_options.hpp"
#include "runner_options.hpp"
#include "setup_options.hpp"

namespace mrpb::cli {

namespace {

struct BenchOptions {
  PlannerOptions planners;
  std::vector<std::string> plugin_files;
  std::string scenarios = "builtin";
  std::string tests;  // names or 1-based numbers; empty: every test
  std::uint64_t seed = 1;
  SetupOptions setup;
  LimitOptions limits;
  std::string cache;
  std::string db;
};

// Whether test `index` (0-based) named `name` is among --tests.
bool testSelected(const std::vector<std::string>& wanted, std::size_t index,
                  const std::string& name) {
  if (wanted.empty()) return true;
  for (const std::string& w : wanted)
    if (w == name || w == std::to_string(index + 1)) return true;
  return false;
}

struct TestRef {
  std::filesystem::path file;
  std::string scenario, test;
  std::size_t index = 0;
};

// Every test that --scenarios and --tests select, each scenario loaded once.
std::vector<TestRef> selectedTests(const BenchOptions& o) {
  const std::vector<std::string> wanted = splitList(o.tests);
  std::vector<TestRef> out;
  for (const auto& spec : splitList(o.scenarios))
    for (const auto& file : resolveScenarios(spec, builtinScenarioDir())) {
      const Scenario s = loadScenario(file);
      for (std::size_t t = 0; t < s.tests.size(); ++t)
        if (testSelected(wanted, t, s.tests[t].name))
          out.push_back({file, s.name, s.tests[t].name, t});
    }
  return out;
}

std::vector<BenchCase> benchCases(const BenchOptions& o, const EpisodeSetup& setup) {
  const std::vector<std::filesystem::path> named(o.plugin_files.begin(), o.plugin_files.end());
  const PluginCatalog catalog = PluginCatalog::discover(named, PluginRegistry::defaultSearchPath());
  const std::vector<TestRef> tests = selectedTests(o);
  std::vector<BenchCase> cases;
  for (const PlannerConfig& config : plannerConfigs(o.planners)) {
    std::string note;
    BenchCase base;
    base.planner = catalog.get(config.planner_id, &note);
    if (!note.empty()) std::fprintf(stderr, "note: %s\n", note.c_str());
    base.params = presetParams(setup.preset, config.planner_id);
    base.params.insert(base.params.end(), config.params.begin(), config.params.end());
    base.full = resolveParamValues(base.planner, base.params);
    base.default_params = config.params.empty();
    base.seed = o.seed;
    base.setup = setup;
    for (const TestRef& t : tests) {
      BenchCase c = base;
      c.scenario_file = t.file;
      c.scenario = t.scenario;
      c.test = t.test;
      c.test_index = t.index;
      if (selectedByFilter(benchName(c))) cases.push_back(std::move(c));
    }
  }
  if (cases.empty())
    throw Error("no benchmark to run: --scenarios '" + o.scenarios + "', --tests '" + o.tests +
                "' and --benchmark_filter select none");
  return cases;
}

// Hands the --benchmark_* flags to Google Benchmark; --benchmark_out is ours, as the runs of
// every configuration's worker go into one file. Returns the --benchmark_out file.
std::string initializeGoogleBenchmark(const std::vector<std::string>& extras) {
  static std::vector<std::string> args;  // Google Benchmark keeps pointers into it
  args = {"mrpb bench"};
  std::string out;
  for (const std::string& a : extras) {
    if (!a.starts_with("--benchmark_"))
      throw Error("unknown option '" + a + "' (Google Benchmark's flags are --benchmark_*=VALUE)");
    if (a.starts_with("--benchmark_out=")) {
      out = a.substr(a.find('=') + 1);
      if (out.empty()) throw Error("--benchmark_out: expected a file name");
    } else if (a.starts_with("--benchmark_out_format=")) {
      if (a != "--benchmark_out_format=json")
        throw Error("'" + a + "': mrpb bench writes --benchmark_out as json only");
    } else {
      args.push_back(a);
    }
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  int argc = static_cast<int>(argv.size());
  benchmark::Initialize(&argc, argv.data());
  if (argc > 1) throw Error(std::string("unrecognised Google Benchmark flag '") + argv[1] + "'");
  return out;
}

void runBenchCommand(const BenchOptions& o, const std::vector<std::string>& extras) {
  BenchDef def;
  def.json_out = initializeGoogleBenchmark(extras);
  const EpisodeSetup setup = resolveSetup(o.setup);
  def.cases = benchCases(o, setup);
  def.cache_dir = o.cache.empty() ? defaultBenchCache() : std::filesystem::path(o.cache);
  def.limits = applyLimitOptions(o.limits, 1);
  def.db = o.db;
  const BenchSummary s = runBench(def);
  std::fprintf(stderr, "%d benchmarks, %d recorded now, %zu failed (recordings: %s)\n",
               s.benchmarks, s.recorded, s.failures.size(), def.cache_dir.c_str());
  for (const std::string& f : s.failures) std::fprintf(stderr, "failed: %s\n", f.c_str());
  if (!def.json_out.empty()) std::fprintf(stderr, "json: %s\n", def.json_out.c_str());
  if (!def.db.empty()) std::fprintf(stderr, "results: %s (bench_runs)\n", def.db.c_str());
  if (!s.failures.empty()) throw CLI::RuntimeError(1);
}

}  // namespace

void addBenchCommand(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  auto* cmd = app.add_subcommand(
      "bench", "Time plan() on each planner's own recorded calls (Google Benchmark)");
  addPlannerOptions(*cmd, o->planners);
  cmd->add_option("--plugin", o->plugin_files, "Also load this plugin file")
      ->check(CLI::ExistingFile);
  cmd->add_option("--scenarios", o->scenarios, "Comma list of builtin | NAME | FILE | DIR")
      ->capture_default_str();
  cmd->add_option("--tests", o->tests,
                  "Comma list of test names or 1-based numbers (default: all)");
  cmd->add_option("--seed", o->seed, "Seed of the recorded episodes and of reset()")
      ->capture_default_str();
  addSetupOptions(*cmd, o->setup);
  addLimitOptions(*cmd, o->limits);
  cmd->add_option("--cache", o->cache,
                  "Folder of cached recordings (default: ~/.cache/mrpb/bench)");
  cmd->add_option("--db", o->db, "Also store the results in this database's bench_runs table");
  cmd->allow_extras();
  cmd->footer(
      "Google Benchmark's flags pass through, e.g. --benchmark_repetitions=5 "
      "--benchmark_filter=teb --benchmark_out=FILE (JSON, for compare.py).");
  cmd->callback([o, cmd] { runBenchCommand(*o, cmd->remaining()); });
}

}  // namespace mrpb::cli
