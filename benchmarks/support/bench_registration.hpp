// Benchmarks whose list depends on what is found at run time (plugins, recordings) register
// once Google Benchmark has read its flags (bench_main.cpp), so that they can leave out setup
// that --benchmark_filter rules out, such as recording an episode.
#pragma once

#include <string>

namespace mrpb::bench {

using Registrar = void (*)();

// Queues `registrar` for bench_main; call it from a namespace-scope initializer. Returns true.
bool registerAtStartup(Registrar registrar);
// Runs the queued registrars in order (bench_main only).
void runStartupRegistrars();

// A benchmark that only reports why it cannot run (missing data or plugin).
void registerSkipped(const std::string& name, const std::string& why);

}  // namespace mrpb::bench
