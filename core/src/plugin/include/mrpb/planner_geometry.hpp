// The host's copy of what a planner hands over through MRPB_EXT_DEBUG_GEOMETRY: checked, capped
// and detached from the plugin's memory, so that it can outlive the next plan() call.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mrpb/planner.h"

namespace mrpb {

// Caps on one call's geometry (docs/viewer.md): a hostile plugin may claim 10^9 points.
inline constexpr std::size_t kMaxGeometryItems = 64;
inline constexpr std::size_t kMaxGeometryPoints = 20000;  // per call, all items together
inline constexpr std::size_t kMaxGeometryName = 64;       // bytes

struct GeometryItem {
  std::string name;
  mrpb_geometry_kind kind = MRPB_GEOMETRY_POLYLINES;
  mrpb_geometry_style style = MRPB_STYLE_CANDIDATE;
  std::vector<mrpb_point2> points;  // finite, map frame
  std::vector<std::uint32_t> ends;  // polylines: exclusive end of each part, the last = size
  std::vector<double> stamps;       // empty, or one per point
};

// Copies `geometry` (may be NULL) into `items` within the caps above. Returns false when
// something was cut or dropped (too many items or points, a malformed part list, a smaller
// struct), so that the caller can say so once.
bool copyGeometry(const mrpb_debug_geometry* geometry, std::vector<GeometryItem>& items);

}  // namespace mrpb
