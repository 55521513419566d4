// The reference path of an episode (shortestDiscPath: the disc's A* cell route, then the tangent
// graph along it), which every episode computes once before its first step for S and T's limit.
#include <benchmark/benchmark.h>

#include "mrpb/distance_field.hpp"
#include "mrpb/error.hpp"
#include "mrpb/reference_path.hpp"
#include "mrpb/surface_distance.hpp"
#include "mrpb_scenes.hpp"

namespace {

void BM_ReferencePath(benchmark::State& state, mrpb::bench::SceneRef scene) {
  mrpb::EpisodeDef def;
  try {
    def = mrpb::bench::mrpbEpisode(scene);
  } catch (const mrpb::Error& e) {
    state.SkipWithError(e.what());
    return;
  }
  const mrpb::SurfaceDistance surface(def.truth);
  const mrpb::DistanceField centres(def.truth);
  const mrpb::ReferencePathDef ref{def.robot.radius, def.goal_xy_tolerance};
  mrpb::ReferencePath p;
  for (auto _ : state) {
    p = mrpb::shortestDiscPath(surface, {def.start.x, def.start.y}, {def.goal.x, def.goal.y}, ref,
                               &centres);
    benchmark::DoNotOptimize(p.points.data());
  }
  state.counters["length_m"] = p.length;
}
BENCHMARK_CAPTURE(BM_ReferencePath, office02_test1, mrpb::bench::SceneRef{"office02", 0})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReferencePath, shopping_mall_test1, mrpb::bench::SceneRef{"shopping_mall", 0})
    ->Unit(benchmark::kMillisecond);

}  // namespace
