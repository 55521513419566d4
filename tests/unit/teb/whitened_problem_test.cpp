// teb_nlopt's variables: the whitened objective's gradient against finite differences, the unit
// step against a dense Levenberg-Marquardt solve, and the origin's moves.
#include "mrpb/teb/whitened_problem.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "corridor_band.hpp"

namespace mrpb::teb {
namespace {

constexpr double kDamping = 10.0;

struct Whitened : CorridorBand {
  Problem problem{cfg, band, inputs(), 1.0};
  std::vector<double> z0 = problem.variables(band);
  WhitenedProblem w;
  int n = problem.numVariables();

  Whitened() { EXPECT_TRUE(w.reset(problem, z0.data(), kDamping)); }
  std::vector<double> gradient(const std::vector<double>& y) {
    std::vector<double> g(n);
    w.evaluate(y.data(), g.data());
    return g;
  }
};

// A deterministic direction with entries of mixed signs and sizes.
std::vector<double> direction(int n, double size) {
  std::vector<double> y(n);
  for (int k = 0; k < n; ++k) y[k] = size * std::sin(1.7 * k + 0.3);
  return y;
}

void expectGradientMatchesFiniteDifferences(Whitened& t, const std::vector<double>& at) {
  const std::vector<double> g = t.gradient(at);
  for (int k = 0; k < t.n; ++k) {
    std::vector<double> y = at;
    const double h = 1e-6;
    y[k] = at[k] + h;
    const double fp = t.w.evaluate(y.data(), nullptr);
    y[k] = at[k] - h;
    const double fm = t.w.evaluate(y.data(), nullptr);
    const double fd = (fp - fm) / (2 * h);
    EXPECT_NEAR(g[k], fd, 1e-4 * std::max(1.0, std::abs(fd))) << "variable " << k;
  }
}

TEST(WhitenedProblem, GradientMatchesFiniteDifferencesAtTheOriginAndAwayFromIt) {
  Whitened t;
  expectGradientMatchesFiniteDifferences(t, std::vector<double>(t.n, 0.0));
  expectGradientMatchesFiniteDifferences(t, direction(t.n, 0.05));
}

TEST(WhitenedProblem, TheOriginIsTheStartAndAnsweredWithoutAnEvaluation) {
  Whitened t;
  std::vector<double> z(t.n);
  t.w.point(nullptr, z.data());
  for (int k = 0; k < t.n; ++k) EXPECT_NEAR(z[k], t.z0[k], 1e-12) << "variable " << k;
  const std::vector<double> zero(t.n, 0.0);
  EXPECT_EQ(t.w.evaluate(zero.data(), nullptr), t.problem.evaluate(t.z0.data(), nullptr, nullptr));
  EXPECT_EQ(t.w.evaluations(), 1);  // the metric's
}

// The unit step y = -g is the Levenberg-Marquardt step of the model in w = (poses, log(dt -
// dt_min)): (S (H + lambda I) S) dw = -S grad, S = dz/dw, here solved densely.
TEST(WhitenedProblem, TheUnitStepIsTheLevenbergMarquardtStep) {
  Whitened t;
  const int n = t.n, b = Problem::kBandwidth;
  std::vector<double> grad(n), band(n * (b + 1));
  t.problem.evaluate(t.z0.data(), grad.data(), band.data());
  const std::vector<double> lower = t.problem.lowerBounds();
  Eigen::VectorXd s(n), g(n);
  for (int r = 0; r < n; ++r) s[r] = std::isfinite(lower[r]) ? t.z0[r] - lower[r] : 1.0;
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n, n);
  for (int r = 0; r < n; ++r) {
    g[r] = s[r] * grad[r];
    for (int c = std::max(0, r - b); c <= r; ++c) {
      h(r, c) = h(c, r) = s[r] * s[c] * (band[r * (b + 1) + r - c] + (r == c ? kDamping : 0.0));
    }
  }
  const Eigen::VectorXd dw = h.ldlt().solve(-g);

  std::vector<double> y = t.gradient(std::vector<double>(n, 0.0));
  for (double& v : y) v = -v;
  std::vector<double> z(n);
  t.w.point(y.data(), z.data());
  for (int r = 0; r < n; ++r) {
    const double expected =
        std::isfinite(lower[r]) ? lower[r] + std::exp(std::log(s[r]) + dw[r]) : t.z0[r] + dw[r];
    EXPECT_NEAR(z[r], expected, 1e-9 * std::max(1.0, std::abs(expected))) << "variable " << r;
  }
}

TEST(WhitenedProblem, RecenterMovesTheOriginToTheBestPointSeen) {
  Whitened t;
  const std::vector<double> step = t.gradient(std::vector<double>(t.n, 0.0));
  double best = t.w.originValue();
  std::vector<double> best_y(t.n, 0.0);
  for (double alpha : {-1.0, -0.3, -0.05, 0.2}) {
    std::vector<double> y = step;
    for (double& v : y) v *= alpha;
    std::vector<double> g(t.n);
    const double f = t.w.evaluate(y.data(), g.data());
    if (f < best) {
      best = f;
      best_y = y;
    }
  }
  ASSERT_LT(best, t.w.originValue());
  EXPECT_EQ(t.w.evaluations(), 5);
  t.w.recenter();
  EXPECT_EQ(t.w.originValue(), best);
  const std::vector<double> zero(t.n, 0.0);
  EXPECT_EQ(t.w.evaluate(zero.data(), nullptr), best);
  // Nothing better since: the origin stays.
  std::vector<double> worse = best_y, g(t.n);
  for (double& v : worse) v = 5.0 - v;
  t.w.evaluate(worse.data(), g.data());
  t.w.recenter();
  EXPECT_EQ(t.w.originValue(), best);
}

TEST(WhitenedProblem, ATinyStepHasAGainRatioOfOne) {
  Whitened t;
  EXPECT_TRUE(std::isnan(t.w.firstStepGain()));
  std::vector<double> y = t.gradient(std::vector<double>(t.n, 0.0));
  for (double& v : y) v *= -1e-4;
  t.w.evaluate(y.data(), nullptr);
  EXPECT_NEAR(t.w.firstStepGain(), 1.0, 1e-3);
}

}  // namespace
}  // namespace mrpb::teb
