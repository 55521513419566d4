// The plugin catalog learns what libraries offer without loading any in this process: a library
// that crashes its loader or never stops listing planners is a problem, not a dead command, and
// one planner id offered twice is never a silent substitution.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>

#include "isolation_support.hpp"
#include "mrpb/error.hpp"
#include "mrpb/plugin_catalog.hpp"
#include "mrpb/suite.hpp"
#include "test_scenes.hpp"

namespace mrpb::testing {
namespace {

using ::testing::HasSubstr;

std::string problemAbout(const PluginCatalog& c, const std::string& file) {
  for (const std::string& p : c.problems())
    if (p.find(file) != std::string::npos) return p;
  return "";
}

TEST(PluginCatalog, ALibraryThatCrashesOrNeverEndsOnTheSearchPathIsOnlyAProblem) {
  const PluginCatalog c = PluginCatalog::discover({}, {kHostilePlugins, kPlugins});
  EXPECT_THAT(problemAbout(c, "libhostile_load_crash.so"),
              HasSubstr("the loader died of signal SIGSEGV"));
  EXPECT_THAT(problemAbout(c, "libhostile_endless_entry.so"),
              HasSubstr("returned more than 256 planners"));
  EXPECT_EQ(c.get("teb_ipopt").id, "teb_ipopt");
  EXPECT_EQ(c.get("hostile_fork").library, kHostilePlugins / "libhostile_fork.so");
  EXPECT_EQ(c.get("hostile_fork").library_sha256,
            fileSha256(kHostilePlugins / "libhostile_fork.so"));
}

TEST(PluginCatalog, ANamedLibraryThatCannotBeLoadedIsAnError) {
  for (const char* file : {"libhostile_load_crash.so", "libhostile_endless_entry.so"}) {
    try {
      PluginCatalog::discover({kHostilePlugins / file}, {});
      FAIL() << file << " was accepted";
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), HasSubstr(file));
    }
  }
}

TEST(PluginCatalog, TwoLibrariesOfTheSearchPathWithOneIdAreRefusedNamingBoth) {
  const PluginCatalog c = PluginCatalog::discover({}, {kPlugins, kHostilePlugins});
  try {
    c.get("dwa");
    FAIL() << "an ambiguous id was resolved";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("libmrpb_dwa.so"));
    EXPECT_THAT(e.what(), HasSubstr("libhostile_shadow_dwa.so"));
    EXPECT_THAT(e.what(), HasSubstr("--plugin"));
  }
}

TEST(PluginCatalog, ANamedLibraryIsTakenOverTheSearchPathWithANote) {
  const auto shadow = kHostilePlugins / "libhostile_shadow_dwa.so";
  const PluginCatalog c = PluginCatalog::discover({shadow}, {kPlugins});
  std::string note;
  EXPECT_EQ(c.get("dwa", &note).library, shadow);
  EXPECT_THAT(note, HasSubstr("is taken from " + shadow.string() + " (--plugin), not from"));
}

// Broken libraries on the search path do not stop a suite of the good ones; an id offered by
// two of them stops it before anything runs, naming both.
TEST(PluginCatalog, ASuiteRunsBesideBrokenLibrariesOnTheSearchPath) {
  const auto dir = freshDir("catalog");
  setenv("MRPB_PLUGIN_PATH", kHostilePlugins.c_str(), 1);
  SuiteDef def = corridorSuite(dir, {{"pure_pursuit_c", {}}, {"hostile_fork", {}}});
  EXPECT_EQ(runSuite(def).succeeded, 2);
  def.planners = {{"dwa", {}}};
  EXPECT_THROW(
      {
        try {
          runSuite(def);
        } catch (const Error& e) {
          EXPECT_THAT(e.what(), HasSubstr("is offered by both"));
          throw;
        }
      },
      Error);
  unsetenv("MRPB_PLUGIN_PATH");
}

TEST(PluginCatalog, ADescriptionFromASandboxIsCheckedBeforeUse) {
  EXPECT_THROW(decodePlannerInfos("not json"), Error);
  EXPECT_THROW(decodePlannerInfos(R"([{"id": 7}])"), Error);
  EXPECT_THROW(decodePlannerInfos(R"([{"id": ")" + std::string(100, 'a') +
                                  R"(", "name": "", "version": "", "summary": "", "library": "",
                                  "params": []}])"),
               Error);
  const std::vector<PlannerInfo> back =
      decodePlannerInfos(encodePlannerInfos(PluginCatalog::discover({}, {kPlugins}).planners()));
  EXPECT_FALSE(back.empty());
}

}  // namespace
}  // namespace mrpb::testing
