// The host extensions of planner.h as a plugin sees them: the host_probe test plugin queries each
// one through the C ABI and reports what it got in its statistics and its log line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "mrpb/planner_instance.hpp"
#include "mrpb/plugin_loader.hpp"

namespace {

using ::testing::HasSubstr;

class HostExtensions : public ::testing::Test {
 protected:
  void SetUp() override {
    registry_.loadFile(std::filesystem::path(MRPB_TEST_PLUGIN_DIR) / "libtest_host_probe.so");
    planner_ = std::make_unique<mrpb::PlannerInstance>(
        registry_.get("host_probe"), mrpb_robot_default(),
        mrpb::EpisodeLabel{"host_probe office02/t3 seed 424242", "office02", "t3"});
  }

  // One plan() call; returns the probe's statistics by name.
  std::map<std::string, double> plan() {
    mrpb_observation obs{};
    obs.struct_size = sizeof(mrpb_observation);
    mrpb_command cmd{};
    double seconds = 0.0;
    EXPECT_EQ(planner_->plan(obs, cmd, seconds), MRPB_STATUS_OK);
    std::vector<double> values;
    planner_->readStats(values);
    std::map<std::string, double> stats;
    for (std::size_t i = 0; i < values.size(); ++i) stats[planner_->statNames()[i]] = values[i];
    return stats;
  }

  mrpb::PluginRegistry registry_;
  std::unique_ptr<mrpb::PlannerInstance> planner_;
};

TEST_F(HostExtensions, EveryExtensionIsOfferedAndAnUnknownIdGivesNull) {
  ASSERT_EQ(planner_->reset(7), MRPB_STATUS_OK);
  const auto stats = plan();
  EXPECT_EQ(stats.at("has_log"), 1.0);
  EXPECT_EQ(stats.at("has_episode"), 1.0);
  EXPECT_EQ(stats.at("has_clock"), 1.0);
  EXPECT_EQ(stats.at("unknown_is_null"), 1.0);
}

TEST_F(HostExtensions, ResetAlreadySeesTheEpisodesSeed) {
  ASSERT_EQ(planner_->reset(424242), MRPB_STATUS_OK);
  EXPECT_EQ(plan().at("seed"), 424242.0);
  ASSERT_EQ(planner_->reset(9), MRPB_STATUS_OK);  // the next episode of the same instance
  EXPECT_EQ(plan().at("seed"), 9.0);
}

TEST_F(HostExtensions, LogLinesArriveTaggedWithTheEpisode) {
  ASSERT_EQ(planner_->reset(424242), MRPB_STATUS_OK);
  ::testing::internal::CaptureStderr();
  plan();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_THAT(err, HasSubstr("[host_probe office02/t3 seed 424242] warning: probe: "
                             "scenario=office02 test=t3 seed=424242 key=host_probe office02/t3 "
                             "seed 424242\n"));
}

TEST_F(HostExtensions, TheClockIsMonotonicAndInSecondsOfTheSteadyClock) {
  ASSERT_EQ(planner_->reset(1), MRPB_STATUS_OK);
  const double before =
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  double last = plan().at("clock");
  EXPECT_GE(last, before);
  for (int i = 0; i < 50; ++i) {
    const auto stats = plan();
    EXPECT_GE(stats.at("clock_step"), 0.0);
    EXPECT_GE(stats.at("clock"), last);
    last = stats.at("clock");
  }
  const double after =
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  EXPECT_LE(last, after);
}

}  // namespace
