// The hand-made inputs, class by class, through the `mrpb` binary as a user would run
// it: each must end with one clean error line (no "internal error", no assertion, no signal),
// the usage, and exit status 2, without writing outside the folders it was given.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "mrpb/machine_info.hpp"
#include "mrpb/results_db.hpp"
#include "process.hpp"
#include "test_scenes.hpp"

namespace {

using mrpb::testing::ProcessResult;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

const std::string kCli = MRPB_CLI;

class HostileInputs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = mrpb::testing::freshDir("hostile");
    corridor = mrpb::testing::writeCorridorScenario(dir);
  }
  ProcessResult mrpb(std::vector<std::string> args) {
    args.insert(args.begin(), kCli);
    return mrpb::testing::runProcess(args, dir, {}, dir);
  }
  // Exit status 2 and "mrpb <command>: error: ...<what>..." first on stderr, nothing worse.
  void expectCleanError(const std::vector<std::string>& args, const std::string& what) {
    const ProcessResult r = mrpb(args);
    std::ostringstream call;
    for (const auto& a : args) call << " " << a.substr(0, 80);
    EXPECT_EQ(r.status, 2) << call.str() << "\n" << r.err;
    EXPECT_THAT(r.err, StartsWith("mrpb " + args.front() + ": error: ")) << call.str();
    EXPECT_THAT(r.err, HasSubstr(what)) << call.str();
    EXPECT_THAT(r.err, Not(HasSubstr("internal error"))) << call.str();
  }
  std::filesystem::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  }
  // The corridor scenario with one line of it replaced.
  std::filesystem::path corridorWith(const std::string& from, const std::string& to) {
    std::string text = mrpb::testing::readWholeFile(corridor);
    text.replace(text.find(from), from.size(), to);
    return write("edited.yaml", text);
  }
  std::filesystem::path dir, corridor;
};

TEST_F(HostileInputs, NonFinitePoses) {
  const std::string map = (dir / "corridor_map.yaml").string();
  const std::vector<std::string> run = {"run", "--planner", "pure_pursuit_c", "--map", map};
  auto with = [&](const std::string& start, const std::string& goal) {
    auto args = run;
    args.insert(args.end(), {"--start=" + start, "--goal=" + goal});
    return args;
  };
  expectCleanError(with("nan,1.5,0", "7,1.5,0"), "--start x: expected a finite coordinate");
  expectCleanError(with("1,1.5,inf", "7,1.5,0"), "--start: expected a finite yaw");
  expectCleanError(with("1,1.5,0", "1e300,1.5,0"), "--goal x: expected a coordinate within");
  expectCleanError(with("1,1.5,0", "70,1.5,0"), "--goal: (70.000000, 1.500000) is outside");
  expectCleanError({"scenarios", corridorWith("[1.0, 1.5, 0.0]", "[.nan, 1.5, 0.0]").string()},
                   "tests[0].start[0]: expected a finite number");
}

// Huge yaws are wrapped, not refused: the scenario's start and the C example's goal run.
TEST_F(HostileInputs, HugeYawsRun) {
  const auto file = corridorWith("start: [1.0, 1.5, 0.0]\n    goal: [7.0, 1.5, 0.0]",
                                 "start: [1.0, 1.5, 1e300]\n    goal: [7.0, 1.5, 1e300]");
  const ProcessResult r = mrpb({"run", "--planner", "pure_pursuit_c", "--scenario", file.string(),
                                "--time-limit", "60", "--out", "out"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("outcome "));
}

TEST_F(HostileInputs, HugeHeadersAndCounts) {
  const std::string header = "P5\n200000 200000\n65535\n";
  write("big.pgm", header + std::string(120 - header.size(), '\0'));
  write("b.pgm", "P5\n20000 20000\n255\n" + std::string(64, '\0'));
  const std::string meta =
      "\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.2\n";
  for (const char* image : {"big.pgm", "b.pgm"}) {
    const auto yaml = write("big.yaml", std::string("image: ") + image + meta);
    expectCleanError({"run", "--planner", "pure_pursuit_c", "--map", yaml.string(), "--start=0,0,0",
                      "--goal=1,1,0"},
                     image);
  }
  expectCleanError({"scenarios", corridorWith("tests:", "laser: {beams: 2000000000}\ntests:")},
                   "laser.beams: expected 1 to 65536 beams");
}

std::string deepWorld() {
  std::string open, close;
  for (int i = 0; i < 10000; ++i) open += "<model name='m'>", close += "</model>";
  return "<sdf><world>" + open + close + "</world></sdf>";
}

TEST_F(HostileInputs, DeepNesting) {
  write("deep.world", deepWorld());
  expectCleanError({"scenarios", corridorWith("map: corridor_map.yaml", "world: deep.world")},
                   "nested more than 64 models deep");
  // The same world where import-mrpb reads office02's.
  std::filesystem::create_directories(dir / "layout/maps");
  std::filesystem::create_directories(dir / "layout/worlds");
  std::filesystem::create_directories(dir / "layout/map10cm/office02");
  write("layout/worlds/office02.world", deepWorld());
  write(
      "layout/map10cm/office02/config.txt",
      "# Test 1\n<arg name=\"initial_pose_x\" default=\"0\"/>\n"
      "<arg name=\"initial_pose_y\" default=\"0\"/>\n<arg name=\"initial_pose_a\" default=\"0\"/>\n"
      "<arg name=\"goal_pose_x\" default=\"1\"/>\n<arg name=\"goal_pose_y\" default=\"0\"/>\n"
      "<arg name=\"goal_pose_a\" default=\"0\"/>\n");
  expectCleanError({"import-mrpb", (dir / "layout").string(), "--out", "imported"},
                   "nested more than 64 models deep");
  EXPECT_FALSE(std::filesystem::exists(dir / "imported/office02.yaml"));
}

// File names with quotes and SQL in them are only names; a foreign SQLite file is left alone.
TEST_F(HostileInputs, QuotedPaths) {
  const std::string odd = "it's \"x\"; DROP TABLE episodes; --.db";
  write(odd, "not a database, only some text of a user's that must stay as it is......");
  const std::string before = mrpb::testing::readWholeFile(dir / odd);
  expectCleanError({"merge", "--into", "all.db", odd}, "not an mrpb results database");
  expectCleanError({"merge", "--into", odd, "all.db"}, "not an mrpb results database");
  expectCleanError({"report", odd, "--out", "report"}, "not an mrpb results database");
  EXPECT_EQ(mrpb::testing::readWholeFile(dir / odd), before);
}

TEST_F(HostileInputs, TraversalNames) {
  std::filesystem::create_directories(dir / "a/b/c");
  const auto bad = corridorWith("name: corridor", "name: ../../../X");
  expectCleanError({"scenarios", bad.string()}, "name: expected a plain name");
  expectCleanError({"generate", "maze", "--name", "../../../X", "--out", "a/b/c/s.yaml"},
                   "--name: expected a plain name");
  // A results database naming that scenario file: the report refuses it and writes no map.
  {
    mrpb::ResultsDb db(dir / "r.db");
    mrpb::EpisodeRecord r;
    r.key = {"p", "c", "s", "../../../X", "t", 1};
    r.scenario_file = bad.string();
    db.insert(r, mrpb::currentMachine());
  }
  expectCleanError({"report", "r.db", "--out", "a/b/c/report"}, "expected a plain name");
  for (const auto& f : std::filesystem::recursive_directory_iterator(dir))
    EXPECT_THAT(f.path().filename().string(), Not(StartsWith("X."))) << f.path();
}

// Names in a results database come from whoever wrote it: the report scripts put them into file
// names only through safe_name, so nothing lands outside --out.
TEST_F(HostileInputs, TraversalNamesFromADatabaseStayInTheReport) {
  {
    mrpb::ResultsDb db(dir / "r.db");
    for (const char* config : {"c1", "c2"}) {  // two configurations: a sweep, with its files
      mrpb::EpisodeRecord r;
      r.key = {"../../../P", config, "s", "/tmp/../../S", "../t", 1};
      r.params = {{"k", config}};
      r.result.outcome = mrpb::Outcome::kSuccess;
      r.result.log = {{0, 1, 1, 0, 0.5, 0, 1, 0.01}, {0.2, 1.1, 1, 0, 0.5, 0, 1, 0.01}};
      r.result.call_status = {0, 0};
      db.insert(r, mrpb::currentMachine());
    }
  }
  std::filesystem::create_directories(dir / "a/b/c");
  const ProcessResult r = mrpb({"report", "r.db", "--out", "a/b/c/report"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto report = std::filesystem::canonical(dir / "a/b/c/report").string();
  for (const auto& f : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string path = std::filesystem::canonical(f.path()).string();
    if (f.is_regular_file() && path.find("/a/") != std::string::npos) {
      EXPECT_THAT(path, StartsWith(report + "/")) << path;
    }
  }
  EXPECT_FALSE(std::filesystem::exists("/tmp/S__t_trajectories.png"));
}

TEST_F(HostileInputs, BadFlags) {
  const std::vector<std::string> suite = {"suite",       "--planners",      "pure_pursuit_c",
                                          "--scenarios", corridor.string(), "--quiet"};
  auto with = [&](std::vector<std::string> extra) {
    auto args = suite;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  expectCleanError(with({"--db", ""}), "--db '': expected");
  for (const char* limit : {"nan", "0", "-5", "inf"})
    expectCleanError(with({"--wall-limit", limit}), "--wall-limit");
  for (const char* seeds : {"-1", "18446744073709551616", "1,x"})
    expectCleanError(with({"--seeds", seeds}), "expected a whole number from 0 to 2^63 - 1");
  expectCleanError(with({"--jobs", "0"}), "expected a whole number from 1 to 256");
  expectCleanError({"reproduce", "--jobs", "0"}, "expected a whole number from 1 to 256");
  expectCleanError({"reproduce", "--wall-limit", "nan"}, "--wall-limit");
  expectCleanError({"generate", "maze", "--seed", "-1", "--out", "g.yaml"}, "seed '-1'");
  expectCleanError({"generate", "maze", "--tests", "0", "--out", "g.yaml"}, "from 1 to 1000");
  expectCleanError({"generate", "maze", "--width", "1e9", "--out", "g.yaml"}, "beyond the limit");
  write("x.db", "");
  expectCleanError({"merge", "--into", "", "x.db"}, "--into '': expected");
  write("params.yaml", "[speed]: 1\n");
  expectCleanError({"run", "--planner", "pure_pursuit_c", "--scenario", corridor.string(),
                    "--params", "params.yaml"},
                   "expected a parameter name");
  expectCleanError({"scenarios", corridorWith("family: static", "family: static\n[a]: 1")},
                   "expected a key that is text");
  write("file", "a file where a folder is wanted");
  expectCleanError(
      {"run", "--planner", "pure_pursuit_c", "--scenario", corridor.string(), "--out", "file/run"},
      "cannot use 'file/run'");
  EXPECT_FALSE(std::filesystem::exists(dir / "mrpb-results.db"));
}

}  // namespace
