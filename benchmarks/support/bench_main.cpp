// mrpb_bench's entry point: Google Benchmark's own main, plus the registrars that need the
// parsed flags (bench_registration.hpp).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <exception>

#include "bench_registration.hpp"

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  try {
    mrpb::bench::runStartupRegistrars();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mrpb_bench: %s\n", e.what());
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
