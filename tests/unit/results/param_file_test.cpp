#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "mrpb/error.hpp"
#include "mrpb/param_file.hpp"
#include "test_scenes.hpp"

namespace {

using ::testing::HasSubstr;

TEST(ConfigId, IsStableAndOrderInsensitiveButValueSensitive) {
  EXPECT_EQ(mrpb::configId({{"a", "1"}, {"b", "2"}}), mrpb::configId({{"b", "2"}, {"a", "1"}}));
  EXPECT_NE(mrpb::configId({{"a", "1"}}), mrpb::configId({{"a", "2"}}));
  EXPECT_NE(mrpb::configId({{"a", "bc"}}), mrpb::configId({{"ab", "c"}}));
  EXPECT_EQ(mrpb::configId({}).size(), 12u);
}

TEST(ParamFile, AssignmentNeedsAKeyAndAnEqualsSign) {
  EXPECT_EQ(mrpb::parseParamAssignment("sim_time=2.5"),
            std::make_pair(std::string("sim_time"), std::string("2.5")));
  EXPECT_EQ(mrpb::parseParamAssignment("mode=a=b").second, "a=b");
  EXPECT_THROW(mrpb::parseParamAssignment("sim_time"), mrpb::Error);
  EXPECT_THROW(mrpb::parseParamAssignment("=3"), mrpb::Error);
}

TEST(ParamFile, SaveThenLoadGivesTheSameListAndPlanner) {
  auto dir = mrpb::testing::freshDir("params");
  mrpb::ParamList list = {{"vx_samples", "5"}, {"sim_time", "1.5"}};
  mrpb::saveParamFile(dir / "p.yaml", "dwa", list);
  std::string planner;
  EXPECT_EQ(mrpb::loadParamFile(dir / "p.yaml", &planner), list);
  EXPECT_EQ(planner, "dwa");
}

TEST(ParamFile, FlatMappingAndErrorsWithLineNumbers) {
  auto dir = mrpb::testing::freshDir("params");
  std::ofstream(dir / "flat.yaml") << "a: 1\nb: true\n";
  EXPECT_EQ(mrpb::loadParamFile(dir / "flat.yaml").size(), 2u);
  std::ofstream(dir / "bad.yaml") << "a: 1\nb: [1, 2]\n";
  try {
    mrpb::loadParamFile(dir / "bad.yaml");
    FAIL();
  } catch (const mrpb::Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.yaml:2"));
    EXPECT_THAT(e.what(), HasSubstr("parameter 'b': expected a scalar value"));
  }
}

}  // namespace
