// Scenario files and Gazebo worlds made to break the loader: names that are paths, poses that
// are not finite or absurdly large, counts that would allocate gigabytes, keys that are not text,
// models nested ten thousand deep. Each must load normalised or fail with mrpb::Error naming
// the file and the field (docs/input-limits.md).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "mrpb/error.hpp"
#include "mrpb/map_io.hpp"
#include "mrpb/scenario.hpp"
#include "mrpb/scenario_import.hpp"
#include "mrpb_test_data.hpp"
#include "scratch_dir.hpp"

namespace mrpb {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// A free 4 x 3 m room at 0.1 m and a scenario on it; `replace` swaps one piece of its text.
class HostileScenario : public ::testing::Test {
 protected:
  void SetUp() override {
    GridInfo info;
    info.width = 40;
    info.height = 30;
    info.resolution = 0.1;
    std::filesystem::create_directories(dir.path() / "maps");
    saveMap(OccupancyGrid(info, kOccupancyFree), dir.path() / "maps" / "room.yaml");
  }
  std::filesystem::path scenario(const std::string& from = "", const std::string& to = "") {
    std::string text = kText;
    if (!from.empty()) {
      const auto at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    return dir.write("s.yaml", text);
  }
  std::string errorOf(const std::string& from, const std::string& to) {
    try {
      loadScenario(scenario(from, to));
    } catch (const Error& e) {
      return e.what();
    }
    return "(no error)";
  }
  static constexpr const char* kText = R"(name: room
family: static
truth: {map: maps/room.yaml}
tests:
  - name: t1
    start: [0.5, 0.5, 0]
    goal: [3.5, 2.5, 1]
)";
  testing::ScratchDir dir;
};

TEST_F(HostileScenario, NamesThatArePathsAreRejected) {
  for (const char* name :
       {"../../../X", "/tmp/X", ".hidden", "a/b", "-dash", "''", "a b", "x\\\\y", "\"\\0\""}) {
    EXPECT_THAT(errorOf("name: room", std::string("name: ") + name),
                AllOf(HasSubstr("s.yaml:1: name: expected a plain name")))
        << name;
  }
  EXPECT_THAT(errorOf("name: room", "name: " + std::string(65, 'a')), HasSubstr("plain name"));
  EXPECT_THAT(errorOf("name: t1", "name: ../t1"), HasSubstr("tests[0].name: expected a plain"));
  EXPECT_EQ(errorOf("name: room", "name: Room_2.v-1"), "(no error)");
}

TEST_F(HostileScenario, HugeYawsAreNormalised) {
  const Scenario s = loadScenario(scenario("start: [0.5, 0.5, 0]\n    goal: [3.5, 2.5, 1]",
                                           "start: [0.5, 0.5, 1e300]\n    goal: [3.5, 2.5, -7.5]"));
  EXPECT_GT(s.tests[0].start.theta, -std::numbers::pi);
  EXPECT_LE(s.tests[0].start.theta, std::numbers::pi);
  EXPECT_NEAR(s.tests[0].goal.theta, -7.5 + 2 * std::numbers::pi, 1e-12);
  EXPECT_EQ(loadScenario(scenario("1]", "-3.141592653589793]")).tests[0].goal.theta,
            3.141592653589793);  // -pi is stored as +pi: (-pi, pi]
}

TEST_F(HostileScenario, NonFiniteOrHugeNumbersAreRejected) {
  EXPECT_THAT(errorOf("[0.5, 0.5, 0]", "[.nan, 0.5, 0]"),
              HasSubstr("tests[0].start[0]: expected a finite number"));
  EXPECT_THAT(errorOf("[0.5, 0.5, 0]", "[0.5, 0.5, .inf]"),
              HasSubstr("tests[0].start[2]: expected a finite number"));
  EXPECT_THAT(errorOf("[3.5, 2.5, 1]", "[1e300, 2.5, 1]"),
              HasSubstr("tests[0].goal[0]: expected a coordinate within"));
  const std::string person = "pedestrians:\n  - waypoints: [[0, 1, 1], [5, 1e300, 1]]\ntests:";
  EXPECT_THAT(errorOf("tests:", person), HasSubstr("pedestrians[0].waypoints[1][1]"));
  EXPECT_THAT(errorOf("tests:", "pedestrians:\n  - waypoints: [[0, 1, 1], [1e30, 2, 1]]\ntests:"),
              HasSubstr("at most 1e6 s"));
  EXPECT_THAT(errorOf("tests:", "robot: {max_vx: 1e300}\ntests:"),
              HasSubstr("robot.max_vx: expected a number in"));
  EXPECT_THAT(errorOf("tests:", "time_limit: 1e300\ntests:"), HasSubstr("time_limit"));
}

TEST_F(HostileScenario, LaserLimits) {
  EXPECT_THAT(errorOf("tests:", "laser: {beams: 2000000000}\ntests:"),
              HasSubstr("laser.beams: expected 1 to 65536 beams"));
  EXPECT_THAT(errorOf("tests:", "laser: {beams: 2e9}\ntests:"),
              HasSubstr("laser.beams: expected an integer"));
  EXPECT_THAT(errorOf("tests:", "laser: {range_max: 1e300}\ntests:"),
              HasSubstr("laser.range_max: expected a number in"));
  EXPECT_THAT(errorOf("tests:", "laser: {fov: 100}\ntests:"), HasSubstr("laser.fov"));
  EXPECT_EQ(errorOf("tests:", "laser: {beams: 541, fov: 4.7, range_max: 30}\ntests:"),
            "(no error)");
}

TEST_F(HostileScenario, KeysThatAreNotTextAreAnError) {
  EXPECT_THAT(errorOf("family: static", "family: static\n[a, b]: 1"),
              HasSubstr("s.yaml:3: (key): expected a key that is text"));
  EXPECT_THAT(errorOf("name: t1", "{x: 1}: 2\n    name: t1"),
              HasSubstr("tests[0]: expected a key"));
}

TEST_F(HostileScenario, ManyUnknownRectanglesOnlyTouchTheirOwnCells) {
  std::string rects = "prior:\n  unknown_rectangles:\n";
  for (int i = 0; i < 20000; ++i) rects += "    - [1.0, 1.0, 1.2, 1.2]\n";
  const Scenario s = loadScenario(scenario("tests:", rects + "tests:"));
  EXPECT_EQ(s.prior.at(11, 11), kOccupancyUnknown);
  EXPECT_EQ(s.prior.at(20, 20), kOccupancyFree);
}

// A name longer than the system allows (the fuzzers' find): is_regular_file would throw
// std::filesystem_error; the loader names the field instead.
TEST_F(HostileScenario, FileNamesTheSystemRefusesAreAnError) {
  const std::string longName = std::string(300, 'm') + ".yaml";
  EXPECT_THAT(errorOf("maps/room.yaml", longName),
              AllOf(HasSubstr("s.yaml:3: truth.map: expected an existing file"),
                    HasSubstr("File name too long")));
  EXPECT_THAT(errorOf("maps/room.yaml", "maps"), HasSubstr("maps: not a regular file"));
  EXPECT_THAT(errorOf("maps/room.yaml", "maps/none.yaml"), HasSubstr("none.yaml: not found"));
}

std::string nestedModels(int depth) {
  std::string open, close;
  for (int i = 0; i < depth; ++i) open += "<model name='m'>", close += "</model>";
  return open + close;
}

TEST_F(HostileScenario, DeeplyNestedModelsAreRefused) {
  dir.write("deep.world", "<sdf><world>" + nestedModels(10000) + "</world></sdf>");
  EXPECT_THAT(errorOf("truth: {map: maps/room.yaml}", "truth: {world: deep.world}"),
              AllOf(HasSubstr("deep.world"), HasSubstr("nested more than 64 models deep")));
  dir.write("state.world", "<sdf><world><state>" + nestedModels(10000) + "</state></world></sdf>");
  EXPECT_THAT(errorOf("truth: {map: maps/room.yaml}", "truth: {world: state.world}"),
              HasSubstr("nested more than 64"));
}

TEST_F(HostileScenario, AWorldTooLargeForAGridIsRefused) {
  const std::string box =
      "<link name='l'><collision name='c'><geometry><box><size>1 1 1</size>"
      "</box></geometry></collision></link>";
  dir.write("far.world", "<sdf><world><model name='a'><pose>-9000 0 0 0 0 0</pose>" + box +
                             "</model><model name='b'><pose>9000 0 0 0 0 0</pose>" + box +
                             "</model></world></sdf>");
  EXPECT_THAT(errorOf("truth: {map: maps/room.yaml}", "truth: {world: far.world}"),
              AllOf(HasSubstr("far.world"), HasSubstr("beyond the limit")));
  dir.write("huge.world", "<sdf><world><model name='a'><pose>1e300 0 0 0 0 0</pose>" + box +
                              "</model></world></sdf>");
  EXPECT_THAT(errorOf("truth: {map: maps/room.yaml}", "truth: {world: huge.world}"),
              AllOf(HasSubstr("huge.world"), HasSubstr("origin x: expected a coordinate within")));
}

// An MRPB layout whose last config.txt is broken: the import fails and writes no scenario.
TEST(HostileImport, AFailedImportLeavesNoScenarioFile) {
  MRPB_REQUIRE_DATA(data);
  testing::ScratchDir dir;
  const auto layout = dir.path() / "mrpb";
  for (const char* sub : {"maps", "worlds"})
    std::filesystem::create_directories(layout),
        std::filesystem::create_directory_symlink(data / sub, layout / sub);
  for (const auto& e : std::filesystem::directory_iterator(data / "map10cm")) {
    const auto to = layout / "map10cm" / e.path().filename();
    std::filesystem::create_directories(to);
    for (const auto& f : std::filesystem::directory_iterator(e.path()))
      std::filesystem::create_symlink(f.path(), to / f.path().filename());
  }
  const auto config = layout / "map10cm" / "shopping_mall_dynamic" / "config.txt";
  std::filesystem::remove(config);
  dir.write("mrpb/map10cm/shopping_mall_dynamic/config.txt",
            "# Test 1\n<arg name=\"initial_pose_x\" default=\"1e300\"/>\n");
  const auto out = dir.path() / "out";
  EXPECT_THROW(importMrpb(layout, out), Error);
  for (const auto& f : std::filesystem::recursive_directory_iterator(out))
    EXPECT_NE(f.path().extension(), ".yaml") << f.path();
}

}  // namespace
}  // namespace mrpb
