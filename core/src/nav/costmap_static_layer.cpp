#include "costmap_static_layer.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "mrpb/error.hpp"

namespace mrpb::costmap {
namespace {

// costmap_2d's StaticLayer::interpretValue.
std::uint8_t interpretValue(std::int8_t v, const CostmapDef& def) {
  if (v == kOccupancyUnknown) return def.track_unknown_space ? kCostUnknown : kCostFree;
  if (v >= def.lethal_threshold) return kCostLethal;
  if (def.trinary) return kCostFree;
  return static_cast<std::uint8_t>(static_cast<double>(v) / def.lethal_threshold * kCostLethal);
}

// The static cell under each master cell centre along one axis (-1 when off the map).
std::vector<int> sampleAxis(int from, int to, double master_origin, double master_res,
                            double map_origin, double map_res, int map_size) {
  std::vector<int> cells(static_cast<std::size_t>(to - from));
  for (int i = from; i < to; ++i) {
    const double w = master_origin + (i + 0.5) * master_res;
    const double m = (w - map_origin) / map_res;
    const int c = w < map_origin ? -1 : static_cast<int>(m);
    cells[static_cast<std::size_t>(i - from)] = c < map_size ? c : -1;
  }
  return cells;
}

}  // namespace

StaticLayer::StaticLayer(const CostmapDef& def, const OccupancyGrid& map)
    : costs_(map.info, kCostUnknown) {
  for (std::size_t i = 0; i < map.data.size(); ++i) {
    const std::int8_t v = map.data[i];
    if (v < kOccupancyUnknown || v > kOccupancyOccupied) {
      throw Error("static map: cell " + std::to_string(i) + " holds " + std::to_string(v) +
                  ", expected -1 (unknown) or 0..100");
    }
    costs_.data[i] = interpretValue(v, def);
  }
}

void StaticLayer::updateBounds(bool rolling, WorldBounds& bounds) {
  if (!rolling && !first_update_) return;
  first_update_ = false;
  const GridInfo& info = costs_.info;
  bounds.touch(info.origin_x, info.origin_y);
  bounds.touch(info.origin_x + info.sizeX(), info.origin_y + info.sizeY());
}

void StaticLayer::updateCosts(CostGrid& master, const CellBox& box) const {
  const GridInfo& m = master.info;
  const GridInfo& s = costs_.info;
  const std::vector<int> sx =
      sampleAxis(box.x0, box.x1, m.origin_x, m.resolution, s.origin_x, s.resolution, s.width);
  const std::vector<int> sy =
      sampleAxis(box.y0, box.y1, m.origin_y, m.resolution, s.origin_y, s.resolution, s.height);
  // The sampled columns are increasing, so those on the map form one run [ia, ib).
  const auto first = std::find_if(sx.begin(), sx.end(), [](int c) { return c >= 0; });
  const auto ia = static_cast<std::size_t>(first - sx.begin());
  const auto ib = static_cast<std::size_t>(std::find(first, sx.end(), -1) - sx.begin());
  // Increasing columns that span no more than their count are consecutive (the map and the
  // master share the resolution): rows copy as blocks.
  const bool consecutive = ia < ib && static_cast<std::size_t>(sx[ib - 1] - sx[ia]) == ib - 1 - ia;
  for (int y = box.y0; y < box.y1; ++y) {
    const int my = sy[static_cast<std::size_t>(y - box.y0)];
    if (my < 0) continue;
    const std::uint8_t* row = &costs_.data[s.index(0, my)];
    std::uint8_t* out = &master.data[m.index(box.x0, y)];
    const int* cols = sx.data();  // a local: byte stores may alias the vector's pointer
    if (consecutive) {
      std::copy_n(row + cols[ia], ib - ia, out + ia);
    } else {
      for (std::size_t i = ia; i < ib; ++i) out[i] = row[cols[i]];
    }
  }
}

}  // namespace mrpb::costmap
