// One DWA plan() through the plugin's C ABI with MRPB's settings (3 x 20 samples, sim_time
// 1.7 s) on a synthetic scene: a 5.5 m local costmap at 0.05 m with corridor walls and a
// doorway, a curved 5 m global plan, the robot moving at 0.4 m/s.
#include <benchmark/benchmark.h>

#include "corridor_scene.hpp"
#include "mrpb/dwa/dwa_plugin.hpp"

namespace {

void BM_DwaPlan(benchmark::State& state) {
  mrpb::bench::planThroughAbi<mrpb::dwa::Dwa>(state, mrpb::bench::CorridorScene(110, 0.05, true));
}
BENCHMARK(BM_DwaPlan)->Unit(benchmark::kMicrosecond);

}  // namespace
