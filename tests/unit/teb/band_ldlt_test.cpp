// The band LDL^T against dense products: solutions, inertia and singularity on matrices built
// from chosen factors.
#include "mrpb/teb/band_ldlt.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace mrpb::teb {
namespace {

// A = L D L^T for a random unit lower band L and the given D, as dense rows and as the band.
struct BandCase {
  int n, b;
  std::vector<std::vector<double>> dense;
  std::vector<double> band;

  BandCase(int n_, int b_, const std::vector<double>& d, unsigned seed) : n(n_), b(b_) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    std::vector<std::vector<double>> l(n, std::vector<double>(n, 0.0));
    for (int r = 0; r < n; ++r) {
      l[r][r] = 1.0;
      for (int c = std::max(0, r - b); c < r; ++c) l[r][c] = u(rng);
    }
    dense.assign(n, std::vector<double>(n, 0.0));
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c)
        for (int k = 0; k < n; ++k) dense[r][c] += l[r][k] * d[k] * l[c][k];
    band.assign(n * (b + 1), 0.0);
    for (int r = 0; r < n; ++r)
      for (int c = std::max(0, r - b); c <= r; ++c) band[r * (b + 1) + r - c] = dense[r][c];
  }

  std::vector<double> times(const std::vector<double>& x) const {
    std::vector<double> y(n, 0.0);
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) y[r] += dense[r][c] * x[c];
    return y;
  }
};

std::vector<double> randomVector(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(n);
  for (double& x : v) x = u(rng);
  return v;
}

void expectSolves(BandCase& m) {
  const std::vector<double> x = randomVector(m.n, 99);
  std::vector<double> rhs = m.times(x);
  solveBandLdlt(m.n, m.b, m.band.data(), rhs.data());
  for (int i = 0; i < m.n; ++i) EXPECT_NEAR(rhs[i], x[i], 1e-9) << "row " << i;
}

TEST(BandLdlt, SolvesAPositiveDefiniteBand) {
  std::vector<double> d(40);
  for (int i = 0; i < 40; ++i) d[i] = 0.5 + (i % 7);
  BandCase m(40, 10, d, 1);
  const BandFactorResult f = factorBandLdlt(m.n, m.b, m.band.data());
  EXPECT_FALSE(f.singular);
  EXPECT_EQ(f.negative_pivots, 0);
  for (int i = 0; i < m.n; ++i) EXPECT_NEAR(m.band[i * (m.b + 1)], d[i], 1e-9);
  expectSolves(m);
}

TEST(BandLdlt, CountsTheNegativeEigenvaluesOfAnIndefiniteBand) {
  const std::vector<double> d = {2.0, -1.0, 3.0, 1.0, -4.0, -0.5, 1.5, 2.5, -3.0, 1.0, 1.0, 2.0};
  BandCase m(12, 3, d, 2);
  const BandFactorResult f = factorBandLdlt(m.n, m.b, m.band.data());
  EXPECT_FALSE(f.singular);
  EXPECT_EQ(f.negative_pivots, 4);
  expectSolves(m);
}

TEST(BandLdlt, HandlesDiagonalAndDenseBandwidths) {
  const std::vector<double> d = {1.0, 2.0, -3.0, 4.0, 5.0};
  for (int b : {0, 1, 4}) {
    BandCase m(5, b, d, 3 + b);
    const BandFactorResult f = factorBandLdlt(m.n, m.b, m.band.data());
    EXPECT_FALSE(f.singular) << "b = " << b;
    EXPECT_EQ(f.negative_pivots, 1) << "b = " << b;
    expectSolves(m);
  }
}

TEST(BandLdlt, ReportsAVanishingPivotAsSingular) {
  BandCase m(6, 2, {1.0, 2.0, 0.0, 1.0, 1.0, 1.0}, 4);
  EXPECT_TRUE(factorBandLdlt(m.n, m.b, m.band.data()).singular);
}

}  // namespace
}  // namespace mrpb::teb
