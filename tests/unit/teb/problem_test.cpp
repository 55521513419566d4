// The assembled objective: its gradient against finite differences, its Gauss-Newton Hessian
// against the exact Hessian where the residuals vanish, and the banded layout.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mrpb/teb/problem.hpp"

namespace mrpb::teb {
namespace {

Band wavyBand() {
  Band b;
  for (int i = 0; i < 7; ++i) {
    b.poses.push_back({0.25 * i, 0.08 * std::sin(1.3 * i), 0.3 * std::cos(0.9 * i)});
  }
  b.dts = {0.31, 0.22, 0.45, 0.28, 0.36, 0.25};
  return b;
}

std::vector<double> finiteDifferenceGradient(const Problem& p, std::vector<double> z) {
  std::vector<double> g(z.size());
  for (std::size_t k = 0; k < z.size(); ++k) {
    const double z0 = z[k], h = 1e-6;
    z[k] = z0 + h;
    const double fp = p.evaluate(z.data(), nullptr, nullptr);
    z[k] = z0 - h;
    const double fm = p.evaluate(z.data(), nullptr, nullptr);
    z[k] = z0;
    g[k] = (fp - fm) / (2 * h);
  }
  return g;
}

TEST(Problem, GradientMatchesFiniteDifferencesWithEveryEdgeFamily) {
  TebConfig cfg;
  cfg.weight_shortest_path = 0.5;
  const Band band = wavyBand();
  const std::vector<Vec2> obstacles{{0.5, 0.35}, {0.8, -0.3}, {1.2, 0.5}, {3.0, 3.0}};
  const std::vector<MovingObstacle> moving{{{1.5, 0.6}, {-0.3, -0.2}, 0.2}};
  const std::vector<Vec2> via{{0.9, 0.1}};
  const Problem p(cfg, band, {obstacles, moving, via, {0.2, 0.1}}, 2.0);
  EXPECT_GT(p.obstacleEdgeCount(), 5);
  const std::vector<double> z = p.variables(band);
  ASSERT_EQ(static_cast<int>(z.size()), 4 * 7 - 7);
  std::vector<double> grad(z.size());
  const double f = p.evaluate(z.data(), grad.data(), nullptr);
  EXPECT_NEAR(f, p.evaluate(z.data(), nullptr, nullptr), 1e-12 * f);
  const std::vector<double> fd = finiteDifferenceGradient(p, z);
  for (std::size_t k = 0; k < z.size(); ++k) {
    EXPECT_NEAR(grad[k], fd[k], 1e-4 * std::max(1.0, std::abs(fd[k]))) << "variable " << k;
  }
}

TEST(Problem, GaussNewtonHessianIsExactWhereOnlyTimeTermsAreActive) {
  // A straight band driven at constant legal speed: every residual but dt vanishes, and dt is
  // linear, so the Gauss-Newton model equals the Hessian of f.
  TebConfig cfg;
  cfg.free_goal_vel = true;
  Band band;
  for (int i = 0; i < 5; ++i) band.poses.push_back({0.1 * i, 0.0, 0.0});
  band.dts.assign(4, 0.3);
  const double v = 0.1 / 0.3 * 10.0 / 11.0;  // the band's own speed: no start acceleration
  const Problem p(cfg, band, {{}, {}, {}, {v, 0.0}}, 1.0);
  const std::vector<double> z = p.variables(band);
  const int n = p.numVariables();
  std::vector<double> grad(n), hb(n * (Problem::kBandwidth + 1));
  p.evaluate(z.data(), grad.data(), hb.data());
  for (int c = 0; c < n; ++c) {
    std::vector<double> zp = z, zm = z, gp(n), gm(n);
    zp[c] += 1e-6;
    zm[c] -= 1e-6;
    p.evaluate(zp.data(), gp.data(), nullptr);
    p.evaluate(zm.data(), gm.data(), nullptr);
    for (int r = c; r < n; ++r) {
      const double fd = (gp[r] - gm[r]) / 2e-6;
      const double gn =
          r - c <= Problem::kBandwidth ? hb[r * (Problem::kBandwidth + 1) + r - c] : 0.0;
      EXPECT_NEAR(gn, fd, 1e-3 * std::max(1.0, std::abs(fd))) << r << "," << c;
    }
  }
  EXPECT_DOUBLE_EQ(hb[0], 2.0 * cfg.weight_optimaltime);  // d^2 (w dt_0^2) / d dt_0^2
}

TEST(Problem, ObstacleTermsAddTheGaussNewtonSumOfTheirEdges) {
  // The obstacle edges' share (problem with obstacles minus without) of f, the gradient and the
  // Hessian band against sum over the associated edges of w e^2, 2 w e J and 2 w J^T J, with J
  // from AutoDiff of ObstacleEdge::error.
  TebConfig cfg;
  const Band band = wavyBand();
  const std::vector<Vec2> obstacles{{0.5, 0.35}, {0.8, -0.3}, {1.2, 0.5}, {0.3, 0.1}, {3, 3}};
  const Problem with(cfg, band, {obstacles, {}, {}, {0.2, 0.1}}, 2.0);
  const Problem without(cfg, band, {{}, {}, {}, {0.2, 0.1}}, 2.0);
  const std::vector<double> z = with.variables(band);
  const int n = with.numVariables(), nb = n * (Problem::kBandwidth + 1);
  std::vector<double> g1(n), g0(n), h1(nb), h0(nb);
  const double f = with.evaluate(z.data(), g1.data(), h1.data()) -
                   without.evaluate(z.data(), g0.data(), h0.data());
  double f_ref = 0.0;
  std::vector<double> g_ref(n), h_ref(nb);
  const EdgeContext ctx{cfg, 2.0};
  const AssociationDef def{cfg.min_obstacle_dist, cfg.obstacle_association_force_inclusion_factor,
                           cfg.obstacle_association_cutoff_factor};
  for (const ObstacleLink& link : associateObstacles(band, obstacles, def)) {
    const ObstacleEdge edge{{}, link.pose, obstacles[link.obstacle]};
    const Pose2& p = band.poses[link.pose];
    const double x[3] = {p.x, p.y, p.theta};
    const auto e = edge.error<double>(x, ctx);
    const auto w = edge.weights(ctx);
    const auto jac = edgeJacobian(edge, x, ctx);
    const int v = 4 * link.pose - 3;
    for (int d = 0; d < 2; ++d) {
      f_ref += w[d] * e[d] * e[d];
      for (int k = 0; k < 3; ++k) {
        g_ref[v + k] += 2 * w[d] * e[d] * jac[d][k];
        for (int l = 0; l <= k; ++l)
          h_ref[(v + k) * (Problem::kBandwidth + 1) + k - l] += 2 * w[d] * jac[d][k] * jac[d][l];
      }
    }
  }
  EXPECT_GT(f_ref, 0.0);
  EXPECT_NEAR(f, f_ref, 1e-12 * f_ref);
  for (int k = 0; k < n; ++k) EXPECT_NEAR(g1[k] - g0[k], g_ref[k], 1e-9) << "variable " << k;
  for (int k = 0; k < nb; ++k) EXPECT_NEAR(h1[k] - h0[k], h_ref[k], 1e-9) << "band entry " << k;
}

TEST(Problem, BandedStructureListsTheLowerTriangleInPackOrder) {
  TebConfig cfg;
  const Band band = wavyBand();
  const Problem p(cfg, band, {}, 1.0);
  const int n = p.numVariables();
  const int nnz = p.hessianNonZeros();
  std::vector<int> rows(nnz), cols(nnz);
  p.hessianStructure(rows.data(), cols.data());
  int expected = 0;
  for (int r = 0; r < n; ++r) expected += std::min(r, Problem::kBandwidth) + 1;
  EXPECT_EQ(nnz, expected);
  std::vector<double> hb(n * (Problem::kBandwidth + 1)), values(nnz), grad(n);
  const std::vector<double> z = p.variables(band);
  p.evaluate(z.data(), grad.data(), hb.data());
  p.packHessian(hb.data(), values.data());
  for (int k = 0; k < nnz; ++k) {
    ASSERT_LE(cols[k], rows[k]);
    ASSERT_LE(rows[k] - cols[k], Problem::kBandwidth);
    EXPECT_EQ(values[k], hb[rows[k] * (Problem::kBandwidth + 1) + rows[k] - cols[k]]);
  }
  // Diagonal of a sum of 2 w J^T J is non-negative.
  for (int r = 0; r < n; ++r) EXPECT_GE(hb[r * (Problem::kBandwidth + 1)], 0.0);
}

TEST(Problem, StoreWritesInteriorPosesAndKeepsTheEnds) {
  TebConfig cfg;
  const Band band = wavyBand();
  const Problem p(cfg, band, {}, 1.0);
  std::vector<double> z = p.variables(band);
  z[1] += 0.5;             // x of pose 1
  z[3] = 2 * M_PI + 0.25;  // yaw of pose 1, normalised on store
  z[4] = 0.9;              // dt_1
  Band out;
  p.store(z.data(), out);
  EXPECT_EQ(out.poses.front().x, band.poses.front().x);
  EXPECT_EQ(out.poses.back().y, band.poses.back().y);
  EXPECT_DOUBLE_EQ(out.poses[1].x, band.poses[1].x + 0.5);
  EXPECT_NEAR(out.poses[1].theta, 0.25, 1e-12);
  EXPECT_EQ(out.dts[1], 0.9);
  const std::vector<double> lb = p.lowerBounds();
  EXPECT_EQ(lb[0], cfg.dt_min);
  EXPECT_EQ(lb[4], cfg.dt_min);
  EXPECT_TRUE(std::isinf(lb[1]));
}

}  // namespace
}  // namespace mrpb::teb
