#include <gtest/gtest.h>

#include <functional>

#include "mrpb/dwa/critics/twirling_critic.hpp"
#include "mrpb/dwa/scored_sampling.hpp"

namespace mrpb::dwa {
namespace {

// A critic whose score is a function of the sample, and which counts its calls.
class FnCritic : public TrajectoryCritic {
 public:
  explicit FnCritic(std::function<double(const mrpb_twist2&)> f, double scale = 1.0)
      : f_(std::move(f)) {
    setScale(scale);
  }
  double score(const Trajectory& t) const override {
    ++calls;
    return f_(t.velocity);
  }
  mutable int calls = 0;

 private:
  std::function<double(const mrpb_twist2&)> f_;
};

TEST(DwaSelection, FirstOfEqualCostsWins) {
  FnCritic flat([](const mrpb_twist2& v) { return v.vx > 0.2 ? 1.0 : 2.0; });
  const TrajectoryCritic* critics[] = {&flat};
  const std::vector<mrpb_twist2> samples{{0.15, 0, 0}, {0.3, 0, 0.5}, {0.3, 0, -0.5}, {0.4, 0, 0}};
  Trajectory best;
  SelectionStats stats;
  ASSERT_TRUE(findBestTrajectory(samples, {0, 0, 0}, {}, critics, best, stats));
  EXPECT_EQ(best.velocity.omega, 0.5);
  EXPECT_EQ(best.cost, 1.0);
  EXPECT_EQ(stats.generated, 4);
  EXPECT_EQ(stats.valid, 4);
  EXPECT_FALSE(best.poses.empty());
}

TEST(DwaSelection, ScoringStopsOnceWorseThanTheBestAndSkipsZeroScales) {
  FnCritic first([](const mrpb_twist2& v) { return 10.0 * v.vx; });
  FnCritic second([](const mrpb_twist2&) { return 0.0; });
  FnCritic off([](const mrpb_twist2&) { return -1.0; }, 0.0);  // would reject if run
  const TrajectoryCritic* critics[] = {&first, &off, &second};
  const std::vector<mrpb_twist2> samples{{0.2, 0, 0}, {0.4, 0, 0}, {0.15, 0, 0}};
  Trajectory best;
  SelectionStats stats;
  ASSERT_TRUE(findBestTrajectory(samples, {0, 0, 0}, {}, critics, best, stats));
  EXPECT_EQ(best.velocity.vx, 0.15);
  EXPECT_DOUBLE_EQ(best.cost, 1.5);
  EXPECT_EQ(first.calls, 3);
  EXPECT_EQ(second.calls, 2);  // not for 0.4: 4 > 2 already
  EXPECT_EQ(off.calls, 0);
  EXPECT_EQ(stats.valid, 3);
}

TEST(DwaSelection, ANegativeScoreRejectsAndNoneValidLeavesMinusSeven) {
  FnCritic veto([](const mrpb_twist2& v) { return v.omega > 0 ? -5.0 : 1.0; });
  TwirlingCritic twirl;
  twirl.setScale(2.0);
  const TrajectoryCritic* critics[] = {&veto, &twirl};
  Trajectory best;
  SelectionStats stats;
  const std::vector<mrpb_twist2> some{{0.2, 0, 0.6}, {0.2, 0, -0.6}, {0.0, 0, 0.0}};
  ASSERT_TRUE(findBestTrajectory(some, {0, 0, 0}, {}, critics, best, stats));
  EXPECT_EQ(best.velocity.omega, -0.6);
  EXPECT_DOUBLE_EQ(best.cost, 1.0 + 2.0 * 0.6);
  EXPECT_EQ(stats.generated, 2);  // (0, 0, 0) yields no trajectory
  EXPECT_EQ(stats.valid, 1);
  const std::vector<mrpb_twist2> bad{{0.2, 0, 0.6}};
  EXPECT_FALSE(findBestTrajectory(bad, {0, 0, 0}, {}, critics, best, stats));
  EXPECT_EQ(best.cost, -7.0);
}

}  // namespace
}  // namespace mrpb::dwa
