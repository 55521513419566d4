// The optimiser's parts: softmax weighting, smoothing, noise, warm start.
#include "mrpb/mppi/optimizer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mrpb/mppi/noise.hpp"
#include "mrpb/mppi/savitzky_golay.hpp"

namespace mrpb::mppi {
namespace {

TEST(Softmax, WeightsSumToOneAndFallByTheTemperature) {
  Eigen::ArrayXf costs(3);
  costs << 10.0f, 10.3f, 10.6f;
  softmaxWeights(costs, 0.3f);
  EXPECT_NEAR(costs.sum(), 1.0f, 1e-6);
  // Each 0.3 of cost more is a factor e less weight.
  EXPECT_NEAR(costs[0] / costs[1], std::exp(1.0f), 1e-4);
  EXPECT_NEAR(costs[1] / costs[2], std::exp(1.0f), 1e-4);
}

TEST(Softmax, HugeCostsDoNotUnderflowTheBest) {
  Eigen::ArrayXf costs(2);
  costs << 1e6f, 2e6f;  // a batch of collisions: the least bad still wins
  softmaxWeights(costs, 0.3f);
  EXPECT_FLOAT_EQ(costs[0], 1.0f);
  EXPECT_FLOAT_EQ(costs[1], 0.0f);
}

ControlSequence sequenceOf(const std::function<float(int)>& f, int n) {
  ControlSequence u;
  u.reset(n);
  for (int j = 0; j < n; ++j) u.vx[j] = u.wz[j] = f(j);
  return u;
}

TEST(SavitzkyGolay, KeepsQuadraticsAndSmoothsNoise) {
  // A quadratic filter reproduces a quadratic wherever its window holds the quadratic.
  auto quadratic = [](int j) { return 0.1f + 0.02f * j - 0.0005f * j * j; };
  ControlSequence u = sequenceOf(quadratic, 30);
  ControlHistory history;
  for (int k = 0; k < 4; ++k) history.vx[k] = history.wz[k] = quadratic(k - 4);
  smooth(u, history);
  for (int j = 0; j + 4 < 30; ++j) EXPECT_NEAR(u.vx[j], quadratic(j), 1e-5) << j;
  // Alternating noise is damped to less than a fifth.
  ControlSequence zigzag = sequenceOf([](int j) { return j % 2 ? 0.1f : -0.1f; }, 30);
  smooth(zigzag, {});
  EXPECT_LT(std::abs(zigzag.wz[10]), 0.2f * 0.1f);
}

TEST(SavitzkyGolay, LeavesShortSequencesAlone) {
  ControlSequence u = sequenceOf([](int j) { return j % 2 ? 0.3f : 0.0f; }, 20);
  const ControlSequence before = u;
  smooth(u, {});
  EXPECT_TRUE((u.vx == before.vx).all());
}

TEST(SavitzkyGolay, HistoryEndsWithTheExecutedControls) {
  ControlHistory history;
  advanceHistory(history, sequenceOf([](int j) { return static_cast<float>(j); }, 30), 3);
  EXPECT_EQ(history.vx, (std::array<float, 4>{0.0f, 0.0f, 1.0f, 2.0f}));
}

TEST(Noise, IsSeededAndGaussian) {
  Batch a(1000, 56), b(1000, 56), c(1000, 56);
  GaussianNoise noise;
  noise.fill(a, 0.2f, callSeed(1, 0));
  noise.fill(c, 0.2f, callSeed(1, 1));
  noise.fill(b, 0.2f, callSeed(1, 0));  // whatever came before
  EXPECT_TRUE((a == b).all());
  EXPECT_FALSE((a == c).all());
  EXPECT_NEAR(a.mean(), 0.0f, 0.005f);
  EXPECT_NEAR(std::sqrt(a.square().mean()), 0.2f, 0.005f);
  EXPECT_NE(callSeed(1, 0), callSeed(2, 0));
}

}  // namespace
}  // namespace mrpb::mppi
