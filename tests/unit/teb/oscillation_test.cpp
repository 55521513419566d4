// TEB's oscillation recovery: a robot that dithers (small mean speed and turn rate, the turn
// rate changing sign) gets its turning direction preferred for the minimum duration after the
// last detection; steady driving, steady turning and a half-empty window do not count.
#include "mrpb/teb/oscillation.hpp"

#include <gtest/gtest.h>

#include <array>

#include "mrpb/teb/edges.hpp"

namespace mrpb::teb {
namespace {

constexpr double kPeriod = 0.2;  // s between calls

// Sends `calls` commands from `start` (s), turning left and right by turns; returns the
// preferred direction of each call.
std::vector<int> dither(OscillationRecovery& o, const TebConfig& cfg, double start, int calls,
                        double v, double measured_omega) {
  std::vector<int> preferred;
  for (int k = 0; k < calls; ++k) {
    const double t = start + k * kPeriod;
    preferred.push_back(o.preferredTurn(cfg, t, measured_omega));
    o.record(cfg, t, v, (k % 2 == 0 ? 0.2 : -0.2));
  }
  return preferred;
}

TEST(OscillationRecovery, DitheringPrefersTheMeasuredTurnUntilTheMinimumDurationPasses) {
  const TebConfig cfg;  // MRPB: window 10 s, recovery 10 s, eps 0.1
  OscillationRecovery o;
  const std::vector<int> first = dither(o, cfg, 0.0, 40, 0.02, -0.1);  // 8 s
  // Nothing before the window holds 5 s of commands; then the right turn (measured) wins.
  EXPECT_EQ(first[24], 0);
  EXPECT_EQ(first[26], -1);
  EXPECT_EQ(first.back(), -1);
  // Driving on steadily: the direction holds for 10 s after the last detection, then ends.
  int last_preferred = -1;
  double ended_at = -1.0;
  for (int k = 0; k < 150; ++k) {
    const double t = 8.0 + k * kPeriod;
    const int p = o.preferredTurn(cfg, t, 0.0);
    if (p == 0 && last_preferred != 0) ended_at = t;
    last_preferred = p;
    o.record(cfg, t, 0.5, 0.0);
  }
  EXPECT_EQ(last_preferred, 0);
  EXPECT_GT(ended_at, 8.0 + 10.0 - 1e-9);
  EXPECT_LT(ended_at, 8.0 + 10.0 + 10.0);
}

TEST(OscillationRecovery, SteadyDrivingOrTurningIsNoOscillation) {
  const TebConfig cfg;
  OscillationRecovery driving, turning;
  for (int k = 0; k < 100; ++k) {
    const double t = k * kPeriod;
    EXPECT_EQ(driving.preferredTurn(cfg, t, 0.0), 0);
    EXPECT_EQ(turning.preferredTurn(cfg, t, 0.3), 0);
    driving.record(cfg, t, 0.5, (k % 2 == 0 ? 0.05 : -0.05));  // fast: mean v too large
    turning.record(cfg, t, 0.0, 0.3);                          // one sign: mean omega too large
  }
}

TEST(OscillationRecovery, OffOrResetPrefersNothing) {
  TebConfig off;
  off.oscillation_recovery = false;
  OscillationRecovery o;
  EXPECT_EQ(dither(o, off, 0.0, 60, 0.0, 0.2).back(), 0);
  const TebConfig cfg;
  EXPECT_EQ(dither(o, cfg, 0.0, 60, 0.0, 0.2).back(), 1);
  o.reset();
  EXPECT_EQ(o.preferredTurn(cfg, 12.0, 0.2), 0);
}

TEST(PreferRotationEdge, PenalisesOnlyTurnsAgainstThePreferredDirection) {
  const TebConfig cfg;
  const EdgeContext ctx{cfg, 1.0};
  const std::array<double, 6> left_turn = {0, 0, 0.1, 0.1, 0, 0.4};
  const std::array<double, 6> right_turn = {0, 0, 0.1, 0.1, 0, -0.2};
  const PreferRotationEdge prefer_left{{}, 0, 1}, prefer_right{{}, 0, -1};
  EXPECT_DOUBLE_EQ(prefer_left.error<double>(left_turn.data(), ctx)[0], 0.0);
  EXPECT_DOUBLE_EQ(prefer_left.error<double>(right_turn.data(), ctx)[0], 0.3);
  EXPECT_DOUBLE_EQ(prefer_right.error<double>(left_turn.data(), ctx)[0], 0.3);
  EXPECT_DOUBLE_EQ(prefer_right.error<double>(right_turn.data(), ctx)[0], 0.0);
}

}  // namespace
}  // namespace mrpb::teb
