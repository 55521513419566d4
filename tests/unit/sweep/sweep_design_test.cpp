// Sweep designs over the test plugin `forward_cxx`, which declares one parameter of each kind:
// speed (real, [0, 1] m/s), repeats (int, [1, 10]), reverse (bool), mode (steady | pulsed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <string>

#include "mrpb/error.hpp"
#include "mrpb/sweep_design.hpp"

namespace {

using mrpb::ParamList;
using mrpb::SweepDesignDef;

std::shared_ptr<mrpb::PlannerType> forward() {
  static mrpb::PluginRegistry registry;
  static bool loaded = false;
  if (!loaded)
    registry.loadFile(std::filesystem::path(MRPB_TEST_PLUGIN_DIR) / "libtest_two_planners.so");
  loaded = true;
  return registry.get("forward_cxx");
}

mrpb::SweepDesign design(const SweepDesignDef& def) {
  return mrpb::makeSweepDesign(forward()->info(), def);
}

// The values of one key across the configurations, in order.
std::vector<std::string> column(const mrpb::SweepDesign& d, const std::string& key) {
  std::vector<std::string> out;
  for (const ParamList& c : d.configs)
    for (const auto& [k, v] : c)
      if (k == key) out.push_back(v);
  return out;
}

// The error message of a design that must fail.
std::string failure(const SweepDesignDef& def) {
  try {
    design(def);
  } catch (const mrpb::Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "the design was accepted";
  return "";
}

TEST(SweepDesign, GridAxesMultiplyWithTheFirstAxisSlowest) {
  SweepDesignDef def;
  def.grid = {"speed=0.1,0.2,0.3", "mode=steady,pulsed"};
  const auto d = design(def);
  EXPECT_EQ(d.swept, (std::vector<std::string>{"speed", "mode"}));
  ASSERT_EQ(d.configs.size(), 6u);
  EXPECT_EQ(d.configs[0], (ParamList{{"speed", "0.1"}, {"mode", "steady"}}));
  EXPECT_EQ(d.configs[1], (ParamList{{"speed", "0.1"}, {"mode", "pulsed"}}));
  EXPECT_EQ(d.configs[5], (ParamList{{"speed", "0.3"}, {"mode", "pulsed"}}));
}

TEST(SweepDesign, SteppedRangesIncludeBothEndsAndKeepTheGivenDecimals) {
  SweepDesignDef def;
  def.ranges = {"speed=0.1:0.5:0.2", "repeats=1:10:3"};
  const auto d = design(def);
  ASSERT_EQ(d.configs.size(), 12u);
  EXPECT_EQ(column(d, "speed"),
            (std::vector<std::string>{"0.1", "0.1", "0.1", "0.1", "0.3", "0.3", "0.3", "0.3", "0.5",
                                      "0.5", "0.5", "0.5"}));
  const auto repeats = column(d, "repeats");
  EXPECT_EQ(std::vector<std::string>(repeats.begin(), repeats.begin() + 4),
            (std::vector<std::string>{"1", "4", "7", "10"}));
}

TEST(SweepDesign, ABareChoiceOrBoolRangeIsEveryValue) {
  SweepDesignDef def;
  def.ranges = {"mode", "reverse"};
  const auto d = design(def);
  ASSERT_EQ(d.configs.size(), 4u);
  EXPECT_EQ(column(d, "mode"), (std::vector<std::string>{"steady", "steady", "pulsed", "pulsed"}));
  EXPECT_EQ(column(d, "reverse"), (std::vector<std::string>{"false", "true", "false", "true"}));
}

TEST(SweepDesign, FixedParametersComeFirstInEveryConfiguration) {
  SweepDesignDef def;
  def.grid = {"speed=0.2,0.4"};
  def.fixed = {{"repeats", "3"}};
  for (const ParamList& c : design(def).configs) {
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c[0], (std::pair<std::string, std::string>{"repeats", "3"}));
  }
}

TEST(SweepDesign, RandomDrawsStayInTheDeclaredOrGivenBounds) {
  SweepDesignDef def;
  def.ranges = {"speed", "repeats=2:5"};
  def.random = 50;
  const auto d = design(def);
  ASSERT_EQ(d.configs.size(), 50u);
  std::set<std::string> repeats;
  for (const auto& s : column(d, "speed")) {
    const double v = std::stod(s);
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
    char six[32];
    std::snprintf(six, sizeof(six), "%.6g", v);
    EXPECT_EQ(s, six);  // six significant digits
  }
  for (const auto& r : column(d, "repeats")) repeats.insert(r);
  EXPECT_EQ(repeats, (std::set<std::string>{"2", "3", "4", "5"}));
}

TEST(SweepDesign, LatinHypercubeHitsEveryStratumOfEveryAxisOnce) {
  SweepDesignDef def;
  def.ranges = {"speed=0.2:0.6", "repeats"};  // repeats: the declared 1..10, ten levels
  def.lhs = 10;
  const auto d = design(def);
  ASSERT_EQ(d.configs.size(), 10u);
  std::vector<int> per_stratum(10, 0);
  for (const auto& s : column(d, "speed")) {
    const double v = std::stod(s);
    ASSERT_GE(v, 0.2);
    ASSERT_LE(v, 0.6);
    ++per_stratum[std::min(9, static_cast<int>((v - 0.2) / 0.04))];
  }
  EXPECT_EQ(per_stratum, std::vector<int>(10, 1));
  std::vector<std::string> reps = column(d, "repeats");
  std::sort(reps.begin(), reps.end(), [](auto& a, auto& b) { return std::stoi(a) < std::stoi(b); });
  EXPECT_EQ(reps, (std::vector<std::string>{"1", "2", "3", "4", "5", "6", "7", "8", "9", "10"}));
}

TEST(SweepDesign, LatinHypercubeSplitsChoicesEvenly) {
  SweepDesignDef def;
  def.ranges = {"speed", "mode"};
  def.lhs = 6;
  std::map<std::string, int> n;
  for (const auto& m : column(design(def), "mode")) ++n[m];
  EXPECT_EQ(n, (std::map<std::string, int>{{"pulsed", 3}, {"steady", 3}}));
}

TEST(SweepDesign, SameSeedSameDesignOtherSeedOtherDesign) {
  SweepDesignDef def;
  def.ranges = {"speed", "repeats"};
  def.lhs = 8;
  def.seed = 7;
  const auto a = design(def), b = design(def);
  EXPECT_EQ(a.configs, b.configs);
  def.seed = 8;
  EXPECT_NE(design(def).configs, a.configs);
  def.lhs = 0;
  def.random = 8;
  EXPECT_NE(design(def).configs, a.configs);
}

TEST(SweepDesign, RepeatedPointsAreKeptOnce) {
  SweepDesignDef def;
  def.ranges = {"reverse"};
  def.random = 30;
  EXPECT_EQ(design(def).configs.size(), 2u);
}

TEST(SweepDesign, ErrorsNameTheKeyAndTheValue) {
  auto expectIn = [](const SweepDesignDef& def, std::vector<std::string> parts) {
    const std::string msg = failure(def);
    for (const auto& p : parts)
      EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  };
  SweepDesignDef d;
  d.grid = {"sped=0.1,0.2"};
  expectIn(d, {"sped", "did you mean 'speed'"});
  d.grid = {"speed=0.1,1.5"};
  expectIn(d, {"speed", "1.5"});
  d.grid = {"repeats=2,2.5"};
  expectIn(d, {"repeats", "2.5", "integer"});
  d.grid = {"mode=steady,bogus"};
  expectIn(d, {"mode", "bogus", "pulsed"});
  d.grid = {"speed"};
  expectIn(d, {"--grid", "speed"});
  d.grid = {};
  d.ranges = {"speed=0.6:0.2:0.1"};
  expectIn(d, {"speed", "above"});
  d.ranges = {"speed=0.1:0.5"};
  expectIn(d, {"speed", "lo:hi:step"});
  d.ranges = {"speed=0:2:0.5"};
  expectIn(d, {"speed", "2"});
  d.ranges = {"speed=a:0.5:0.1"};
  expectIn(d, {"speed", "a"});
  d.ranges = {"speed=0.1:0.5:0"};
  expectIn(d, {"speed", "step"});
  d.ranges = {"mode=1:2"};
  expectIn(d, {"mode", "no range"});
  d.ranges = {"speed=0.1:0.5:0.1"};
  d.grid = {"speed=0.2"};
  expectIn(d, {"speed", "twice"});
  d.grid = {};
  d.fixed = {{"speed", "0.3"}};
  expectIn(d, {"speed", "--param"});
  d.fixed = {{"repeats", "99"}};
  expectIn(d, {"repeats", "99"});
  d.fixed = {};
  d.random = 3;
  d.lhs = 3;
  expectIn(d, {"--random", "--lhs"});
  expectIn(SweepDesignDef{}, {"nothing to sweep"});
}

}  // namespace
