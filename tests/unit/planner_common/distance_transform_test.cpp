#include "mrpb/plugin/distance_transform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace mrpb::plugin {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<double> bruteForce(const std::vector<double>& f, double far) {
  std::vector<double> d(f.size(), far);
  for (std::size_t q = 0; q < f.size(); ++q)
    for (std::size_t p = 0; p < f.size(); ++p)
      if (f[p] < far) {
        const double dq = double(q) - double(p);
        d[q] = std::min(d[q], dq * dq + f[p]);
      }
  return d;
}

TEST(LowerEnvelope, MatchesBruteForceOnRandomLines) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> value(0, 30);
  std::bernoulli_distribution empty(0.6);
  for (double far : {kInf, 1e20}) {
    LowerEnvelope envelope(far);
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<double> f(1 + trial % 37);
      for (double& v : f) v = empty(rng) ? far : value(rng);
      std::vector<double> d(f.size());
      envelope.transform(f, d);  // reused across lines of different lengths
      EXPECT_EQ(d, bruteForce(f, far)) << "trial " << trial;
    }
  }
}

TEST(LowerEnvelope, ALineWithoutObstaclesIsFarEverywhere) {
  for (double far : {kInf, 1e20}) {
    const std::vector<double> f(5, far);
    std::vector<double> d(5, 0.0);
    LowerEnvelope(far).transform(f, d);
    EXPECT_EQ(d, f);
  }
}

TEST(LowerEnvelope, SquaredCellDistanceToTheNearestZero) {
  const std::vector<double> f{kInf, 0.0, kInf, kInf, kInf, kInf, 0.0};
  std::vector<double> d(f.size());
  LowerEnvelope(kInf).transform(f, d);
  EXPECT_EQ(d, (std::vector<double>{1, 0, 1, 4, 4, 1, 0}));
}

}  // namespace
}  // namespace mrpb::plugin
