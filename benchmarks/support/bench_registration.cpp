#include "bench_registration.hpp"

#include <benchmark/benchmark.h>

#include <regex>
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

bool selectedByFilter(const std::string& name) {
  std::string filter = benchmark::GetBenchmarkFilter();
  if (filter.empty() || filter == "all") return true;
  const bool negated = filter.front() == '-';
  if (negated) filter.erase(0, 1);
  const bool found = std::regex_search(name, std::regex(filter, std::regex::extended));
  return found != negated;
}

void registerSkipped(const std::string& name, const std::string& why) {
  benchmark::RegisterBenchmark(
      name.c_str(), [why](benchmark::State& state) { state.SkipWithError(why.c_str()); });
}

}  // namespace mrpb::bench
