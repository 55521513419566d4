// Baseline: the cost of the angle wrap every planner calls in its inner loops.
#include <benchmark/benchmark.h>

#include "mrpb/geometry.hpp"

static void BM_NormalizeAngle(benchmark::State& state) {
  double a = 0.0;
  for (auto _ : state) {
    a = mrpb::normalizeAngle(a + 2.9);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_NormalizeAngle);
