// The exact EDT of a full 5 cm MRPB map (office02, 600 x 600 cells) and one bicubic clearance
// query, the two costs of computing d_i.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "bench_data.hpp"
#include "mrpb/distance_field.hpp"
#include "mrpb/map_io.hpp"

namespace {

bool loadOffice02(benchmark::State& state, mrpb::OccupancyGrid& map) {
  const auto data = mrpb::bench::mrpbDataDir();
  if (!data) {
    state.SkipWithError("MRPB data not found: set MRPB_DATA");
    return false;
  }
  map = mrpb::loadMap(*data / "maps/office02/map.yaml");
  return true;
}

void BM_DistanceFieldOffice02(benchmark::State& state) {
  mrpb::OccupancyGrid map;
  if (!loadOffice02(state, map)) return;
  for (auto _ : state) {
    mrpb::DistanceField field(map);
    benchmark::DoNotOptimize(field.cellDistance(300, 300));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(map.info.size()));
}
BENCHMARK(BM_DistanceFieldOffice02)->Unit(benchmark::kMillisecond);

void BM_DistanceFieldBicubicQuery(benchmark::State& state) {
  mrpb::OccupancyGrid map;
  if (!loadOffice02(state, map)) return;
  const mrpb::DistanceField field(map);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> x(map.info.origin_x, map.info.origin_x + map.info.sizeX());
  std::uniform_real_distribution<double> y(map.info.origin_y, map.info.origin_y + map.info.sizeY());
  std::vector<std::pair<double, double>> points(1024);
  for (auto& p : points) p = {x(rng), y(rng)};
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [px, py] = points[i++ & 1023U];
    benchmark::DoNotOptimize(field.distance(px, py));
  }
}
BENCHMARK(BM_DistanceFieldBicubicQuery);

}  // namespace
