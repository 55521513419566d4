#include "bench_registration.hpp"

#include <benchmark/benchmark.h>

#include <vector>

namespace mrpb::bench {

namespace {

std::vector<Registrar>& registrars() {
  static std::vector<Registrar> queue;
  return queue;
}

}  // namespace

bool registerAtStartup(Registrar registrar) {
  registrars().push_back(registrar);
  return true;
}

void runStartupRegistrars() {
  for (Registrar r : registrars()) r();
}

void registerSkipped(const std::string& name, const std::string& why) {
  benchmark::RegisterBenchmark(
      name.c_str(), [why](benchmark::State& state) { state.SkipWithError(why.c_str()); });
}

}  // namespace mrpb::bench
