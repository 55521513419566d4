// The loader's contract: every planner is found with its schema, and each way a library can be
// wrong gives its own clear message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mrpb/error.hpp"
#include "mrpb/planner_instance.hpp"
#include "mrpb/plugin_loader.hpp"

namespace {

using ::testing::HasSubstr;

const std::filesystem::path kTestPlugins = MRPB_TEST_PLUGIN_DIR;
const std::filesystem::path kPlugins = MRPB_PLUGIN_BUILD_DIR;

std::string loadError(mrpb::PluginRegistry& r, const std::filesystem::path& file) {
  try {
    r.loadFile(file);
  } catch (const mrpb::Error& e) {
    return e.what();
  }
  return "";
}

TEST(PluginLoader, FindsThePlainCExampleWithItsSchema) {
  mrpb::PluginRegistry r;
  r.loadFile(kPlugins / "libmrpb_pure_pursuit_c.so");
  auto type = r.get("pure_pursuit_c");
  EXPECT_EQ(type->version(), "1.0.0");
  const mrpb::ParamInfo* p = type->findParam("lookahead");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->kind, MRPB_PARAM_DOUBLE);
  EXPECT_DOUBLE_EQ(p->default_value, 0.6);
  EXPECT_EQ(p->unit, "m");
  EXPECT_EQ(p->defaultText(), "0.6");
  EXPECT_THAT(type->info().features, ::testing::ElementsAre("uses-costmap", "uses-global-path"));
}

TEST(PluginLoader, APlannerWithoutFeaturesDeclaresNone) {
  mrpb::PluginRegistry r;
  r.loadFile(kTestPlugins / "libtest_two_planners.so");
  EXPECT_TRUE(r.get("forward_cxx")->info().features.empty());
}

TEST(PluginLoader, OneLibraryMayOfferSeveralPlanners) {
  mrpb::PluginRegistry r;
  r.loadFile(kTestPlugins / "libtest_two_planners.so");
  ASSERT_EQ(r.planners().size(), 2u);
  EXPECT_EQ(r.planners()[0]->id(), "forward_cxx");
  EXPECT_EQ(r.planners()[1]->id(), "throwing_cxx");
  const mrpb::ParamInfo* mode = r.planners()[0]->findParam("mode");
  ASSERT_NE(mode, nullptr);
  EXPECT_EQ(mode->kind, MRPB_PARAM_CHOICE);
  EXPECT_THAT(mode->choices, ::testing::ElementsAre("steady", "pulsed"));
  EXPECT_EQ(mode->defaultText(), "steady");
}

TEST(PluginLoader, MissingFile) {
  mrpb::PluginRegistry r;
  EXPECT_THAT(loadError(r, kTestPlugins / "libnothing_here.so"),
              HasSubstr("plugin file not found"));
}

TEST(PluginLoader, NotAPlugin) {
  mrpb::PluginRegistry r;
  EXPECT_THAT(loadError(r, kTestPlugins / "libtest_no_entry.so"),
              HasSubstr("not an mrpb planner plugin (no symbol mrpb_planner_entry_v1)"));
}

TEST(PluginLoader, AbiMajorMismatchNamesBothVersions) {
  mrpb::PluginRegistry r;
  EXPECT_THAT(loadError(r, kTestPlugins / "libtest_abi_v2.so"),
              HasSubstr("plugin built for planner ABI 2, this mrpb speaks ABI 1"));
}

TEST(PluginLoader, DescriptorTooSmall) {
  mrpb::PluginRegistry r;
  EXPECT_THAT(loadError(r, kTestPlugins / "libtest_small_struct.so"),
              HasSubstr("descriptor struct_size 16 is smaller than ABI 1.0's"));
}

TEST(PluginLoader, DuplicateIdNamesTheFirstLibrary) {
  mrpb::PluginRegistry r;
  r.loadFile(kPlugins / "libmrpb_pure_pursuit_c.so");
  std::string e = loadError(r, kTestPlugins / "libtest_duplicate_id.so");
  EXPECT_THAT(e, HasSubstr("duplicate planner id 'pure_pursuit_c'"));
  EXPECT_THAT(e, HasSubstr("libmrpb_pure_pursuit_c.so"));
}

TEST(PluginLoader, WhatPlannerHForbidsIsRefusedByName) {
  const std::pair<const char*, const char*> cases[] = {
      {"libtest_bad_id.so", "planner 'Bad-Id': id is not of [a-z0-9_]+"},
      {"libtest_bad_default.so", "parameter 0 ('speed'): default 2 is outside its range [0, 1]"},
      {"libtest_null_fn.so", "('null_fn'): descriptor's plan is NULL"},
      {"libtest_twice.so", "planner 1: duplicate planner id 'twice' in the same library"},
      {"libtest_bad_feature.so", "features[1] 'Uses_Scan' is not of [a-z0-9-]+"}};
  for (const auto& [file, message] : cases) {
    mrpb::PluginRegistry r;
    EXPECT_THAT(loadError(r, kTestPlugins / file), HasSubstr(message)) << file;
  }
}

TEST(PluginLoader, TextFromAPluginIsCutAtItsLimit) {
  const std::string huge(10000, 'x');
  EXPECT_EQ(mrpb::pluginText(huge.c_str()).size(),
            mrpb::kMaxPluginText + std::string(" [cut at 4096 bytes]").size());
  EXPECT_EQ(mrpb::pluginText(nullptr), "");
  EXPECT_EQ(mrpb::pluginText("short"), "short");
}

TEST(PluginLoader, ScanningKeepsGoodPluginsAndReportsBadOnes) {
  mrpb::PluginRegistry r;
  r.loadDirectories({kTestPlugins});
  EXPECT_NO_THROW(r.get("forward_cxx"));
  EXPECT_NO_THROW(r.get("test_crash"));
  EXPECT_GE(r.problems().size(), 7u);  // no entry, ABI 2, small struct, the four above
}

TEST(PluginLoader, UnknownPlannerSuggestsTheClosestId) {
  mrpb::PluginRegistry r;
  r.loadFile(kPlugins / "libmrpb_pure_pursuit_c.so");
  try {
    r.get("pure_pursit_c");
    FAIL();
  } catch (const mrpb::Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("did you mean 'pure_pursuit_c'?"));
  }
}

class ParamTest : public ::testing::Test {
 protected:
  void SetUp() override { registry.loadFile(kTestPlugins / "libtest_two_planners.so"); }
  std::string setError(const std::string& key, const std::string& text) {
    mrpb::PlannerInstance p(registry.get("forward_cxx"), mrpb_robot_default());
    try {
      p.setParam(key, text);
    } catch (const mrpb::Error& e) {
      return e.what();
    }
    return "";
  }
  mrpb::PluginRegistry registry;
};

TEST_F(ParamTest, UnknownParameterSuggestsTheClosestName) {
  EXPECT_THAT(setError("sped", "0.2"), HasSubstr("has no parameter 'sped'; did you mean 'speed'?"));
}

TEST_F(ParamTest, WrongTypeSaysWhatWasExpected) {
  EXPECT_THAT(setError("speed", "fast"), HasSubstr("expected a real number"));
  EXPECT_THAT(setError("repeats", "2.5"), HasSubstr("expected an integer"));
  EXPECT_THAT(setError("reverse", "maybe"), HasSubstr("expected a boolean"));
  EXPECT_THAT(setError("mode", "wobbly"), HasSubstr("expected one of steady, pulsed"));
}

TEST_F(ParamTest, OutOfRangeGivesTheRange) {
  EXPECT_THAT(setError("speed", "1.5"), HasSubstr("expected a number in [0, 1]"));
  EXPECT_THAT(setError("repeats", "11"), HasSubstr("expected an integer in [1, 10]"));
}

TEST_F(ParamTest, ValuesReachThePlannerAndAreRecorded) {
  mrpb::PlannerInstance p(registry.get("forward_cxx"), mrpb_robot_default());
  p.setParam("speed", "0.7");
  p.setParam("reverse", "true");
  p.setParam("mode", "pulsed");
  ASSERT_EQ(p.reset(1), MRPB_STATUS_OK);
  mrpb_observation obs{};
  mrpb_command cmd{};
  double seconds = -1.0;
  ASSERT_EQ(p.plan(obs, cmd, seconds), MRPB_STATUS_OK);
  EXPECT_DOUBLE_EQ(cmd.velocity.vx, -0.7);
  EXPECT_GE(seconds, 0.0);
  ASSERT_EQ(p.plan(obs, cmd, seconds), MRPB_STATUS_OK);
  EXPECT_DOUBLE_EQ(cmd.velocity.vx, 0.0);  // pulsed
  EXPECT_EQ(p.paramValues().at("speed"), "0.7");
  EXPECT_EQ(p.paramValues().at("repeats"), "2");
  ASSERT_EQ(p.statNames().size(), 1u);
  std::vector<double> stats;
  p.readStats(stats);
  EXPECT_DOUBLE_EQ(stats[0], 2.0);
}

TEST_F(ParamTest, ExceptionsBecomeErrorStatusWithTheMessage) {
  mrpb::PlannerInstance p(registry.get("throwing_cxx"), mrpb_robot_default());
  mrpb_observation obs{};
  mrpb_command cmd{};
  double seconds = 0.0;
  EXPECT_EQ(p.plan(obs, cmd, seconds), MRPB_STATUS_ERROR);
  EXPECT_EQ(p.lastError(), "solver exploded");
}

}  // namespace
