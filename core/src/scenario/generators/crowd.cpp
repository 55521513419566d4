// An open space (no walls, as MRPB's six_people) crossed by people on looping scripts; the
// robot has to pass through them to the far side.
#include <cmath>
#include <numbers>

#include "layout.hpp"

namespace mrpb::generators {
namespace {

constexpr double kMinSpeed = 0.15;  // m/s, MRPB's walking speeds
constexpr double kMaxSpeed = 0.4;

double round1(double v) { return std::round(v * 10.0) / 10.0; }

}  // namespace

Layout makeCrowd(const GenerateDef& def, Rng& rng) {
  const double hw = (def.width > 0 ? def.width : 8.0) / 2;  // the people's area
  const double h = def.height > 0 ? def.height : 9.0;
  Canvas canvas(-hw - 2.0, -6.0, hw + 2.0, h + 3.0, def.resolution, kOccupancyFree);
  Layout layout;
  layout.map = std::move(canvas.grid());
  const int people = def.people > 0 ? def.people : 6;
  for (int i = 0; i < people; ++i) {
    // Out and back along a random line through the area, or round a triangle.
    std::vector<Vec2> pts;
    const int corners = rng.chance(0.5) ? 2 : 3;
    for (int k = 0; k < corners; ++k)
      pts.push_back({round1(rng.uniform(-hw, hw)), round1(rng.uniform(-1.0, h - 1.0))});
    pts.push_back(pts[0]);
    const double speed = rng.uniform(kMinSpeed, kMaxSpeed);
    Pedestrian p{"person" + std::to_string(i + 1), 0.25, true, {{0.0, pts[0]}}};
    for (std::size_t k = 1; k < pts.size(); ++k) {
      const double len = std::hypot(pts[k].x - pts[k - 1].x, pts[k].y - pts[k - 1].y);
      p.waypoints.push_back({p.waypoints.back().time + std::max(0.1, round1(len / speed)), pts[k]});
    }
    layout.pedestrians.push_back(std::move(p));
  }
  const double up = std::numbers::pi / 2;
  layout.test_hints = {{{0.0, -4.0, up}, {0.0, h + 0.5, up}},
                       {{-hw + 1.0, -4.0, up}, {hw - 1.0, h + 0.5, up}},
                       {{hw - 1.0, h + 0.5, -up}, {-hw + 1.0, -4.0, -up}}};
  layout.description = "Open space crossed by " + std::to_string(people) + " walking people";
  return layout;
}

}  // namespace mrpb::generators
