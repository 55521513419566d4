// People as MRPB's actors walk: out along a short leg and back, holding still at each end.
#include <algorithm>
#include <cmath>

#include "layout.hpp"

namespace mrpb::generators {
namespace {

double round1(double v) { return std::round(v * 10.0) / 10.0; }

}  // namespace

Pedestrian pacingPerson(std::string name, Vec2 a, Vec2 b, double speed, double pause) {
  const double walk = std::max(0.1, round1(std::hypot(b.x - a.x, b.y - a.y) / speed));
  const double hold = round1(pause);
  return {std::move(name),
          0.25,
          true,
          {{0.0, a}, {walk, b}, {walk + hold, b}, {2 * walk + hold, a}, {2 * (walk + hold), a}}};
}

}  // namespace mrpb::generators
