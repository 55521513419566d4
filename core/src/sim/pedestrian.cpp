// Gazebo <actor> trajectory semantics: linear between timed waypoints; with `loop` the script
// restarts at the first waypoint once the last waypoint's time has elapsed (a jump unless the
// script is closed); without it the pedestrian stays at the last waypoint. Before the first
// waypoint's time it stands at the first waypoint.
#include "mrpb/pedestrian.hpp"

#include <algorithm>
#include <cmath>

#include "mrpb/error.hpp"

namespace mrpb {
namespace {

// Where on the script time t falls: the segment [index, index + 1] and the fraction along it,
// or a standstill at waypoint `index` (fraction 0, moving false).
struct ScriptPoint {
  std::size_t index = 0;
  double fraction = 0.0;
  bool moving = false;
};

ScriptPoint locate(const Pedestrian& p, double t) {
  const auto& w = p.waypoints;
  if (w.empty()) throw Error("pedestrian '" + p.name + "': the script has no waypoints");
  const double start = w.front().time;
  const double end = w.back().time;
  if (w.size() == 1 || t < start) return {};
  if (p.loop) {
    t = start + std::fmod(t - start, end - start);
  } else if (t >= end) {
    return {w.size() - 1, 0.0, false};
  }
  // First waypoint strictly later than t: t lies in [w[k-1].time, w[k].time).
  const auto later =
      std::upper_bound(w.begin(), w.end(), t, [](double v, const auto& wp) { return v < wp.time; });
  const auto k = static_cast<std::size_t>(
      std::clamp<std::ptrdiff_t>(later - w.begin(), 1, static_cast<std::ptrdiff_t>(w.size()) - 1));
  const double span = w[k].time - w[k - 1].time;
  return {k - 1, (t - w[k - 1].time) / span, true};
}

}  // namespace

Vec2 Pedestrian::positionAt(double t) const {
  const ScriptPoint s = locate(*this, t);
  const Vec2 a = waypoints[s.index].position;
  if (!s.moving) return a;
  const Vec2 b = waypoints[s.index + 1].position;
  return {a.x + s.fraction * (b.x - a.x), a.y + s.fraction * (b.y - a.y)};
}

Vec2 Pedestrian::velocityAt(double t) const {
  const ScriptPoint s = locate(*this, t);
  if (!s.moving) return {};
  const PedestrianWaypoint& a = waypoints[s.index];
  const PedestrianWaypoint& b = waypoints[s.index + 1];
  const double span = b.time - a.time;
  return {(b.position.x - a.position.x) / span, (b.position.y - a.position.y) / span};
}

}  // namespace mrpb
