// Each edge's error against hand-computed values, and its AutoDiff Jacobian against central
// finite differences.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "mrpb/teb/edges.hpp"

namespace mrpb::teb {
namespace {

template <class E>
std::array<double, E::kDim> errorOf(const E& edge, const std::array<double, E::kVars>& x,
                                    const EdgeContext& c) {
  return edge.template error<double>(x.data(), c);
}

// The AutoDiff Jacobian equals the central difference quotient at x (away from kinks).
template <class E>
void expectJacobianMatches(const E& edge, const std::array<double, E::kVars>& x,
                           const EdgeContext& c) {
  constexpr int N = E::kVars;
  const typename E::Jacobian jac = edgeJacobian(edge, x.data(), c);
  constexpr double h = 1e-6;
  for (int k = 0; k < N; ++k) {
    auto xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    const auto ep = errorOf(edge, xp, c), em = errorOf(edge, xm, c);
    for (int d = 0; d < E::kDim; ++d) {
      const double fd = (ep[d] - em[d]) / (2 * h);
      EXPECT_NEAR(jac[d][k], fd, 1e-5 * std::max(1.0, std::abs(fd)))
          << "component " << d << ", variable " << k;
    }
  }
}

// ObstacleEdge::terms (the problem's hot path) against error() and its AutoDiff Jacobian.
void expectObstacleTermsMatch(const ObstacleEdge& edge, const std::array<double, 3>& x,
                              const EdgeContext& c) {
  const double dx = x[0] - edge.obstacle.x, dy = x[1] - edge.obstacle.y;
  const double d = std::sqrt(dx * dx + dy * dy + 1e-12);
  const ObstacleEdge::Terms t = ObstacleEdge::terms(d, ObstacleEdge::TermsDef::of(c.cfg));
  const auto e = errorOf(edge, x, c);
  EXPECT_NEAR(t.e0, e[0], 1e-15);
  EXPECT_NEAR(t.e1, e[1], 1e-15);
  const ObstacleEdge::Jacobian ad = edgeJacobian(edge, x.data(), c);
  const std::array<double, 2> de{t.de0, t.de1};
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(de[k] * dx / d, ad[k][0], 1e-12) << "component " << k;
    EXPECT_NEAR(de[k] * dy / d, ad[k][1], 1e-12) << "component " << k;
    EXPECT_EQ(ad[k][2], 0.0);
  }
  EXPECT_GE(ObstacleEdge::reach(c.cfg), d * (e[0] != 0.0 || e[1] != 0.0));
}

class EdgesTest : public ::testing::Test {
 protected:
  TebConfig cfg;  // MRPB defaults: eps 0.1, max_vel_x 0.55, backwards 0.2, theta 0.3, ...
  EdgeContext ctx{cfg, 1.0};
};

TEST_F(EdgesTest, VelocityPenalisesSpeedAndTurnRateBeyondTheMargins) {
  const VelocityEdge e{{}, 0};
  // v = 0.3 / 0.5 * g(30) = 0.6 * 30/31, above 0.55 - 0.1; omega = 0.2 / 0.5 = 0.4 > 0.3 - 0.1.
  const std::array<double, 7> x{0, 0, 0, 0.3, 0, 0.2, 0.5};
  const auto err = errorOf(e, x, ctx);
  EXPECT_NEAR(err[0], 0.6 * 30.0 / 31.0 - 0.45, 1e-9);
  EXPECT_NEAR(err[1], 0.4 - 0.2, 1e-9);
  EXPECT_EQ(e.weights(ctx)[0], 2.0);
  EXPECT_EQ(e.weights(ctx)[1], 1.0);
  // Backwards at 0.3 m/s: below -0.2 + 0.1.
  const auto back = errorOf(e, {0, 0, 0, -0.15, 0, 0, 0.5}, ctx);
  EXPECT_NEAR(back[0], -0.1 + 0.3 * 15.0 / 16.0, 1e-9);
  EXPECT_EQ(back[1], 0.0);
  expectJacobianMatches(e, {0.1, -0.2, 0.3, 0.45, 0.05, 0.9, 0.4}, ctx);
  expectJacobianMatches(e, {0.0, 0.0, 3.0, -0.3, 0.1, -3.0, 0.3}, ctx);  // yaw wraps
}

TEST_F(EdgesTest, AccelerationUsesTheMeanOfBothIntervals) {
  const AccelerationEdge e{{}, 0};
  const std::array<double, 11> x{0, 0, 0, 0.2, 0, 0, 0.5, 0, 0.3, 0.5, 0.5};
  const auto err = errorOf(e, x, ctx);
  const double v1 = 0.4 * 20.0 / 21.0, v2 = 0.6 * 30.0 / 31.0;
  EXPECT_NEAR(err[0], 2.0 * (v2 - v1) / 1.0 - 0.2, 1e-9);  // acc_lim_x 0.3 - eps
  EXPECT_NEAR(err[1], 2.0 * 0.6 / 1.0 - 0.4, 1e-9);        // acc_lim_theta 0.5 - eps
  expectJacobianMatches(e, {0, 0, 0.1, 0.25, 0.05, 0.3, 0.4, 0.2, 0.9, 0.3, 0.45}, ctx);
}

TEST_F(EdgesTest, BoundaryAccelerationStartsFromTheRobotAndStopsAtTheGoal) {
  const std::array<double, 7> x{0, 0, 0, 0.3, 0, 0, 0.5};
  const double vs = 0.6 * 30.0 / 31.0;
  const BoundaryAccelerationEdge start{{}, 0, true, 0.1, 0.0};
  EXPECT_NEAR(errorOf(start, x, ctx)[0], (vs - 0.1) / 0.5 - 0.2, 1e-9);
  const BoundaryAccelerationEdge goal{{}, 3, false, 0.0, 0.0};
  EXPECT_NEAR(errorOf(goal, x, ctx)[0], vs / 0.5 - 0.2, 1e-9);
  EXPECT_EQ(goal.poses()[0], 3);
  EXPECT_EQ(goal.dts()[0], 3);
  expectJacobianMatches(start, {0, 0, 0.2, 0.2, 0.1, 0.5, 0.35}, ctx);
  expectJacobianMatches(goal, {0, 0, 0.2, 0.2, 0.1, 0.5, 0.35}, ctx);
}

TEST_F(EdgesTest, KinematicsMeasuresTheNonHolonomicResidualAndReversing) {
  const KinematicsEdge e{{}, 0};
  const auto err = errorOf(e, {0, 0, 0, 1, 0.5, 0.4}, ctx);
  EXPECT_NEAR(err[0], (1 + std::cos(0.4)) * 0.5 - std::sin(0.4), 1e-9);
  EXPECT_EQ(err[1], 0.0);
  const auto back = errorOf(e, {0, 0, 0, -0.5, 0, 0}, ctx);
  EXPECT_EQ(back[0], 0.0);
  EXPECT_NEAR(back[1], 0.5, 1e-9);
  EXPECT_EQ(e.weights(ctx)[0], 1000.0);
  expectJacobianMatches(e, {0.1, 0.2, 0.3, 0.8, 0.6, 0.7}, ctx);
  expectJacobianMatches(e, {0.1, 0.2, 0.3, -0.8, -0.1, 0.2}, ctx);
}

TEST_F(EdgesTest, TimeOptimalAndShortestPath) {
  EXPECT_EQ(errorOf(TimeOptimalEdge{{}, 2}, {0.7}, ctx)[0], 0.7);
  EXPECT_NEAR(errorOf(ShortestPathEdge{{}, 0}, {1, 1, 0, 4, 5, 0}, ctx)[0], 5.0, 1e-9);
  expectJacobianMatches(TimeOptimalEdge{{}, 0}, {0.3}, ctx);
  expectJacobianMatches(ShortestPathEdge{{}, 0}, {1, 1, 0, 4, 5, 0}, ctx);
}

TEST_F(EdgesTest, ObstacleAppliesTheCostExponentAndInflation) {
  const ObstacleEdge e{{}, 1, {0.3, 0.0}};
  const auto err = errorOf(e, {0, 0, 0}, ctx);
  EXPECT_NEAR(err[0], 0.4 * std::pow(0.2 / 0.4, 4), 1e-9);  // (0.4 + 0.1 - 0.3) raised
  EXPECT_NEAR(err[1], 0.6 - 0.3, 1e-9);
  const EdgeContext doubled{cfg, 4.0};
  EXPECT_EQ(e.weights(doubled)[0], 200.0);
  EXPECT_EQ(e.weights(doubled)[1], 0.2);
  const auto far = errorOf(e, {-0.5, 0, 0}, ctx);
  EXPECT_EQ(far[0], 0.0);
  EXPECT_EQ(far[1], 0.0);
  expectJacobianMatches(e, {0.05, 0.12, 0.4}, ctx);
  expectObstacleTermsMatch(e, {0.05, 0.12, 0.4}, ctx);  // both terms active
  expectObstacleTermsMatch(e, {-0.25, 0.1, 0.4}, ctx);  // inflation only: d = 0.56
  expectObstacleTermsMatch(e, {-0.4, 0.3, 0.4}, ctx);   // beyond inflation: zero
  cfg.obstacle_cost_exponent = 2.5;                     // pow() instead of multiplications
  expectObstacleTermsMatch(e, {0.05, 0.12, 0.4}, ctx);
  cfg.obstacle_cost_exponent = 1.0;
  expectObstacleTermsMatch(e, {0.05, 0.12, 0.4}, ctx);
  cfg.inflation_dist = 0.3;  // below min_obstacle_dist: no inflation term
  expectObstacleTermsMatch(e, {0.05, 0.12, 0.4}, ctx);
}

TEST_F(EdgesTest, DynamicObstacleIsPredictedAlongTheBandTime) {
  const DynamicObstacleEdge e{{}, 1, {{1.0, 0.0}, {-1.0, 0.0}, 0.2}, 0.5};
  const auto err = errorOf(e, {0, 0, 0}, ctx);  // centre at (0.5, 0): d = 0.5 - 0.2
  EXPECT_NEAR(err[0], 0.5 - 0.3, 1e-9);
  EXPECT_NEAR(err[1], 0.6 - 0.3, 1e-9);
  EXPECT_EQ(e.weights(ctx)[0], 10.0);
  EXPECT_EQ(e.weights(ctx)[1], 0.2);
  expectJacobianMatches(e, {0.1, -0.2, 0.0}, ctx);
}

TEST_F(EdgesTest, ViaPointPullsByDistance) {
  const ViaPointEdge e{{}, 1, {4, 6}};
  EXPECT_NEAR(errorOf(e, {1, 2, 0}, ctx)[0], 5.0, 1e-9);
  expectJacobianMatches(e, {1, 2, 0}, ctx);
}

TEST_F(EdgesTest, ExactArcLengthUsesTheArcOfTheTurn) {
  cfg.exact_arc_length = true;
  const VelocityEdge e{{}, 0};
  // A quarter circle of radius 1: chord sqrt(2), arc pi/2, time 10 s.
  const auto err = errorOf(e, {0, 0, 0, 1, 1, M_PI / 2, 10.0}, ctx);
  EXPECT_EQ(err[0], 0.0);
  cfg.max_vel_x = 0.05;  // v = pi/20 * g(100) against 0.05 - 0.1
  EXPECT_NEAR(errorOf(e, {0, 0, 0, 1, 1, M_PI / 2, 10.0}, ctx)[0], M_PI / 20 * 100.0 / 101.0 + 0.05,
              1e-9);
  expectJacobianMatches(e, {0, 0, 0.1, 1, 0.8, 1.2, 3.0}, ctx);
}

// The motion edges' hand-derived Jacobians equal AutoDiff's on random segments: poses within a
// metre, any headings, intervals of 0.05-0.6 s, so that every penalty is met below, inside and
// above its band.
template <class E>
void expectHandJacobianMatchesAutoDiff(const E& edge, const EdgeContext& c) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-1.0, 1.0), yaw(-3.1, 3.1), dt(0.05, 0.6);
  int active = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::array<double, E::kVars> x{};
    for (int p = 0; p < E::kPoses; ++p) {
      x[3 * p] = pos(rng);
      x[3 * p + 1] = pos(rng);
      x[3 * p + 2] = yaw(rng);
    }
    for (int t = 0; t < E::kDts; ++t) x[3 * E::kPoses + t] = dt(rng);
    const typename E::Jacobian hand = jacobianOf(edge, x.data(), c);
    const typename E::Jacobian ad = edgeJacobian(edge, x.data(), c);
    for (int d = 0; d < E::kDim; ++d) {
      for (int k = 0; k < E::kVars; ++k) {
        ASSERT_NEAR(hand[d][k], ad[d][k], 1e-9 * std::max(1.0, std::abs(ad[d][k])))
            << "trial " << trial << ", component " << d << ", variable " << k;
        active += hand[d][k] != 0.0;
      }
    }
  }
  EXPECT_GT(active, 400);
}

TEST_F(EdgesTest, MotionEdgesHandJacobiansMatchAutoDiff) {
  expectHandJacobianMatchesAutoDiff(VelocityEdge{{}, 1}, ctx);
  expectHandJacobianMatchesAutoDiff(AccelerationEdge{{}, 1}, ctx);
  expectHandJacobianMatchesAutoDiff(BoundaryAccelerationEdge{{}, 0, true, 0.3, 0.1}, ctx);
  expectHandJacobianMatchesAutoDiff(BoundaryAccelerationEdge{{}, 4, false, 0.0, 0.0}, ctx);
  expectHandJacobianMatchesAutoDiff(KinematicsEdge{{}, 1}, ctx);
}

TEST_F(EdgesTest, MotionEdgesFallBackToAutoDiffWithExactArcLength) {
  cfg.exact_arc_length = true;
  expectHandJacobianMatchesAutoDiff(VelocityEdge{{}, 1}, ctx);
  expectHandJacobianMatchesAutoDiff(AccelerationEdge{{}, 1}, ctx);
}

}  // namespace
}  // namespace mrpb::teb
