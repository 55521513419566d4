// An open space (no walls, as MRPB's six_people) crossed by people pacing as its actors do; the
// robot has to pass through them to the far side.
#include <cmath>
#include <numbers>

#include "layout.hpp"

namespace mrpb::generators {
namespace {

// six_people's actors: legs of 4-6 m at 0.15-0.28 m/s, standing 5-10 s where they turn.
constexpr PacingDef kPacing{0.15, 0.28, 4.0, 6.0, 5.0, 10.0};

double round1(double v) { return std::round(v * 10.0) / 10.0; }

}  // namespace

Layout makeCrowd(const GenerateDef& def, Rng& rng) {
  const double hw = (def.width > 0 ? def.width : 8.0) / 2;  // the people's area
  const double h = def.height > 0 ? def.height : 9.0;
  Canvas canvas(-hw - 2.0, -6.0, hw + 2.0, h + 3.0, def.resolution, kOccupancyFree);
  Layout layout;
  layout.map = std::move(canvas.grid());
  const int people = def.people > 0 ? def.people : 6;
  auto inside = [&](Vec2 p) { return std::abs(p.x) <= hw && p.y >= -1.0 && p.y <= h - 1.0; };
  for (int i = 0; i < people; ++i) {
    // A leg in a random direction from a random point, both ends inside the area.
    Vec2 a, b;
    do {
      a = {round1(rng.uniform(-hw, hw)), round1(rng.uniform(-1.0, h - 1.0))};
      const double heading = rng.uniform(-std::numbers::pi, std::numbers::pi);
      const double leg = rng.uniform(kPacing.min_leg, kPacing.max_leg);
      b = {round1(a.x + leg * std::cos(heading)), round1(a.y + leg * std::sin(heading))};
    } while (!inside(b));
    layout.pedestrians.push_back(pacingPerson("person" + std::to_string(i + 1), a, b,
                                              rng.uniform(kPacing.min_speed, kPacing.max_speed),
                                              rng.uniform(kPacing.min_pause, kPacing.max_pause)));
  }
  const double up = std::numbers::pi / 2;
  layout.test_hints = {{{0.0, -4.0, up}, {0.0, h + 0.5, up}},
                       {{-hw + 1.0, -4.0, up}, {hw - 1.0, h + 0.5, up}},
                       {{hw - 1.0, h + 0.5, -up}, {-hw + 1.0, -4.0, -up}}};
  layout.description = "Open space crossed by " + std::to_string(people) + " walking people";
  return layout;
}

}  // namespace mrpb::generators
