// mrpb as others build against it: docs/examples/my_planner (the plugin of
// docs/writing-a-planner.md) configured and built out of tree against the build tree's CMake
// package, loaded by `mrpb plugins` and driven by `mrpb run`; and `cmake --install` into a
// fresh prefix, whose `mrpb` finds the installed plugins and built-in scenarios, not the build
// tree's.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "process.hpp"
#include "test_scenes.hpp"

namespace {

namespace fs = std::filesystem;
using mrpb::testing::ProcessResult;
using mrpb::testing::runProcess;
using ::testing::HasSubstr;

const fs::path kSource = MRPB_SOURCE_DIR;
const fs::path kBuild = MRPB_BUILD_DIR;

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Configures and builds the documented example against the package in `mrpb_dir`.
fs::path buildExample(const fs::path& scratch, const fs::path& mrpb_dir) {
  const fs::path build = scratch / "my_planner-build";
  const ProcessResult configure =
      runProcess({MRPB_CMAKE, "-S", (kSource / "docs/examples/my_planner").string(), "-B",
                  build.string(), "-G", MRPB_CMAKE_GENERATOR, "-DCMAKE_BUILD_TYPE=Release",
                  "-DCMAKE_CXX_COMPILER=" MRPB_CXX_COMPILER, "-Dmrpb_DIR=" + mrpb_dir.string()},
                 scratch);
  EXPECT_EQ(configure.status, 0) << configure.out << configure.err;
  const ProcessResult compile = runProcess({MRPB_CMAKE, "--build", build.string()}, scratch);
  EXPECT_EQ(compile.status, 0) << compile.out << compile.err;
  return build;
}

TEST(OutOfTreePlugin, TheDocumentedExampleBuildsAgainstTheBuildTreeAndRuns) {
  const fs::path dir = mrpb::testing::freshDir("install");
  const fs::path plugin_dir = buildExample(dir, kBuild);
  ASSERT_TRUE(fs::exists(plugin_dir / "libmy_planner.so"));
  const std::vector<std::string> env = {"MRPB_PLUGIN_PATH=" + plugin_dir.string()};

  const ProcessResult listed = runProcess({MRPB_CLI, "plugins"}, dir, env);
  ASSERT_EQ(listed.status, 0) << listed.err;
  EXPECT_THAT(listed.out, HasSubstr("my_planner  My planner (carrot follower)  v1.0.0"));
  EXPECT_THAT(listed.out, HasSubstr("\n  features: uses-global-path, uses-scan\n"));
  EXPECT_THAT(listed.out, HasSubstr("lookahead"));
  EXPECT_THAT(listed.out, HasSubstr("reverse_at_walls"));
  EXPECT_THAT(listed.err, ::testing::Not(HasSubstr("skipped")));

  const fs::path scenario = mrpb::testing::writeCorridorScenario(dir);
  const ProcessResult run =
      runProcess({MRPB_CLI, "run", "--planner", "my_planner", "--scenario", scenario.string(),
                  "--param", "max_speed=0.4", "--out", (dir / "run").string()},
                 dir, env);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto summary =
      nlohmann::json::parse(mrpb::testing::readWholeFile(dir / "run/summary.json"));
  EXPECT_EQ(summary["outcome"], "success") << summary["detail"];
  EXPECT_EQ(summary["planner"]["id"], "my_planner");
  EXPECT_EQ(summary["planner"]["params"]["max_speed"], "0.4");
  EXPECT_GT(summary["metrics"]["S"].get<double>(), 5.5);  // start and goal are 6 m apart
  const auto csv = linesOf(mrpb::testing::readWholeFile(dir / "run/log.csv"));
  ASSERT_FALSE(csv.empty());
  EXPECT_THAT(csv[0], ::testing::EndsWith(",carrot_index,clearance"));
}

// Each test installs into its own prefix: CTest runs the tests of this file in parallel.
class Installed : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch = mrpb::testing::freshDir("install");
    const ProcessResult r = runProcess(
        {MRPB_CMAKE, "--install", kBuild.string(), "--prefix", prefix().string()}, scratch);
    ASSERT_EQ(r.status, 0) << r.out << r.err;
  }
  void TearDown() override { fs::remove_all(scratch); }
  // The installed mrpb, with none of the environment that would point it elsewhere.
  ProcessResult installedMrpb(const std::vector<std::string>& args) const {
    std::vector<std::string> argv = {(prefix() / MRPB_INSTALL_BINDIR / "mrpb").string()};
    argv.insert(argv.end(), args.begin(), args.end());
    return runProcess(argv, scratch, {"MRPB_PLUGIN_PATH=", "MRPB_BUILTIN_SCENARIOS="});
  }
  fs::path prefix() const { return scratch / "prefix"; }
  fs::path scratch;
};

TEST_F(Installed, ThePrefixHoldsTheProgramHeadersPackageScenariosAndScripts) {
  for (const fs::path& f : {fs::path(MRPB_INSTALL_BINDIR) / "mrpb",
                            fs::path(MRPB_INSTALL_INCLUDEDIR) / "mrpb/planner.h",
                            fs::path(MRPB_INSTALL_INCLUDEDIR) / "mrpb/planner.hpp",
                            fs::path(MRPB_INSTALL_LIBDIR) / "cmake/mrpb/mrpbConfig.cmake",
                            fs::path(MRPB_INSTALL_LIBDIR) / "cmake/mrpb/mrpbConfigVersion.cmake",
                            fs::path(MRPB_INSTALL_LIBDIR) / "cmake/mrpb/mrpbTargets.cmake",
                            fs::path(MRPB_INSTALL_LIBDIR) / "cmake/mrpb/MrpbPlannerPlugin.cmake",
                            fs::path(MRPB_INSTALL_DATADIR) / "mrpb/scripts/report.py",
                            fs::path(MRPB_INSTALL_DATADIR) / "mrpb/scripts/pgm.py",
                            fs::path(MRPB_INSTALL_DATADIR) / "mrpb/scripts/report_tables.py",
                            fs::path(MRPB_INSTALL_DATADIR) / "mrpb/scripts/report_plots.py",
                            fs::path(MRPB_INSTALL_DATADIR) / "mrpb/scripts/compute_report.py",
                            fs::path(MRPB_INSTALL_DATADIR) / "mrpb/scripts/report_common.py",
                            fs::path(MRPB_INSTALL_DATADIR) / "mrpb/scenarios/office.yaml",
                            fs::path(MRPB_INSTALL_DATADIR) / "mrpb/scenarios/maps/office.pgm"})
    EXPECT_TRUE(fs::exists(prefix() / f)) << f;
  // The package's target points at the installed headers, not at the source tree.
  const std::string targets =
      mrpb::testing::readWholeFile(prefix() / MRPB_INSTALL_LIBDIR / "cmake/mrpb/mrpbTargets.cmake");
  EXPECT_THAT(targets, HasSubstr("mrpb::planner_api"));
  EXPECT_THAT(targets, ::testing::Not(HasSubstr(kSource.string())));
}

TEST_F(Installed, ItListsTheInstalledPlugins) {
  const ProcessResult r = installedMrpb({"plugins", "--brief"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  for (const char* id : {"dwa", "teb_ipopt", "teb_nlopt", "ompl_geometric", "ompl_control",
                         "teb_ompl", "mppi", "rpp", "pure_pursuit_c"})
    EXPECT_THAT(r.out, HasSubstr(std::string(id) + "  ")) << id;
  const fs::path plugins = prefix() / MRPB_INSTALL_LIBDIR / "mrpb/plugins";
  int from = 0;
  for (const std::string& line : linesOf(r.out)) {
    if (!line.starts_with("  from ")) continue;
    EXPECT_THAT(line, ::testing::StartsWith("  from " + plugins.string() + "/")) << line;
    ++from;
  }
  EXPECT_EQ(from, 9);
}

TEST_F(Installed, ItListsTheBuiltInScenariosFromShare) {
  const ProcessResult r = installedMrpb({"scenarios", "builtin"});
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path share = prefix() / MRPB_INSTALL_DATADIR / "mrpb/scenarios";
  std::set<std::string> expected, listed;
  for (const auto& e : fs::directory_iterator(kSource / "scenarios"))
    if (e.path().extension() == ".yaml") expected.insert(e.path().filename().string());
  for (const std::string& line : linesOf(r.out)) {
    if (!line.starts_with("    file ")) continue;
    const fs::path file = line.substr(9);
    EXPECT_EQ(file.parent_path(), share) << line;
    listed.insert(file.filename().string());
  }
  EXPECT_EQ(listed, expected);
}

// Configures and builds, against the package in `mrpb_dir`, a one-file plugin whose source is
// `source`; returns the build's result.
ProcessResult buildOneFilePlugin(const fs::path& scratch, const std::string& name,
                                 const std::string& source, const fs::path& mrpb_dir) {
  const fs::path project = scratch / name;
  fs::create_directories(project);
  std::ofstream(project / "CMakeLists.txt")
      << "cmake_minimum_required(VERSION 3.22)\nproject(" << name
      << " LANGUAGES CXX)\nfind_package(mrpb REQUIRED)\nmrpb_add_planner_plugin(" << name
      << " SOURCES plugin.cpp)\n";
  std::ofstream(project / "plugin.cpp") << source;
  const fs::path build = project / "build";
  const ProcessResult configure = runProcess(
      {MRPB_CMAKE, "-S", project.string(), "-B", build.string(), "-G", MRPB_CMAKE_GENERATOR,
       "-DCMAKE_CXX_COMPILER=" MRPB_CXX_COMPILER, "-Dmrpb_DIR=" + mrpb_dir.string()},
      scratch);
  EXPECT_EQ(configure.status, 0) << configure.out << configure.err;
  return runProcess({MRPB_CMAKE, "--build", build.string()}, scratch);
}

// A plugin sees the plugin ABI and its two helpers, and none of the host: the host's headers
// are not installed, so including one fails to compile.
TEST_F(Installed, APluginSeesThePluginHeadersAndNoHostHeader) {
  std::set<std::string> headers;
  for (const auto& e : fs::directory_iterator(prefix() / MRPB_INSTALL_INCLUDEDIR / "mrpb"))
    headers.insert(e.path().filename().string());
  EXPECT_EQ(headers,
            (std::set<std::string>{"error.hpp", "geometry.hpp", "planner.h", "planner.hpp"}));

  const fs::path package = prefix() / MRPB_INSTALL_LIBDIR / "cmake/mrpb";
  const std::string plugin_only =
      "#include \"mrpb/error.hpp\"\n#include \"mrpb/geometry.hpp\"\n"
      "#include \"mrpb/planner.hpp\"\nint probe() { return 0; }\n";
  const ProcessResult good = buildOneFilePlugin(scratch, "plugin_only", plugin_only, package);
  EXPECT_EQ(good.status, 0) << good.out << good.err;

  const ProcessResult host = buildOneFilePlugin(
      scratch, "host_header", "#include \"mrpb/world.hpp\"\n" + plugin_only, package);
  EXPECT_NE(host.status, 0);
  EXPECT_THAT(host.out + host.err, HasSubstr("mrpb/world.hpp"));
}

// The promise: a planner built out of tree against the installed package is timed by
// the installed `mrpb bench`, and its JSON goes through Google Benchmark's compare.py.
TEST_F(Installed, ItBenchmarksAnOutOfTreePluginBuiltAgainstTheInstalledPackage) {
  const fs::path plugin_dir = buildExample(scratch, prefix() / MRPB_INSTALL_LIBDIR / "cmake/mrpb");
  const fs::path plugin = plugin_dir / "libmy_planner.so";
  ASSERT_TRUE(fs::exists(plugin));
  const fs::path scenario = mrpb::testing::writeCorridorScenario(scratch);
  for (const char* json : {"a.json", "b.json"}) {
    const ProcessResult r = installedMrpb(
        {"bench", "--planners", "my_planner", "--plugin", plugin.string(), "--scenarios",
         scenario.string(), "--cache", (scratch / "cache").string(), "--benchmark_min_time=0.05",
         "--benchmark_out=" + (scratch / json).string()});
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_THAT(r.out, HasSubstr("PlannerCall/my_planner/corridor/"));
  }
  const fs::path compare = "/usr/share/benchmark/compare.py";
  if (!fs::exists(compare)) GTEST_SKIP() << compare << " missing (libbenchmark-tools)";
  const ProcessResult cmp =
      runProcess({"/usr/bin/python3", compare.string(), "benchmarks", (scratch / "a.json").string(),
                  (scratch / "b.json").string()},
                 scratch);
  ASSERT_EQ(cmp.status, 0) << cmp.out << cmp.err;
  EXPECT_THAT(cmp.out, HasSubstr("PlannerCall/my_planner/corridor/"));
}

}  // namespace
