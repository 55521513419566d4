#include <algorithm>
#include <cmath>

#include "layout.hpp"
#include "mrpb/input_limits.hpp"

namespace mrpb::generators {

Rng::Rng(std::uint64_t seed) {
  for (std::uint64_t& s : state_) {
    seed += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = seed;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    s = z ^ (z >> 31);
  }
}

std::uint64_t Rng::next() {
  auto rotl = [](std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); };
  const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
  const std::uint64_t t = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= t;
  state_[3] = rotl(state_[3], 45);
  return result;
}

double Rng::uniform(double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
}

int Rng::below(int n) {
  return static_cast<int>((next() >> 11) % static_cast<std::uint64_t>(std::max(n, 1)));
}

Canvas::Canvas(double x0, double y0, double x1, double y1, double resolution, std::int8_t fill) {
  GridInfo info;
  info.resolution = resolution;
  info.origin_x = x0;
  info.origin_y = y0;
  // Checked in doubles before the grid exists: --width 1e9 must not overflow an int.
  const double width = std::round((x1 - x0) / resolution);
  const double height = std::round((y1 - y0) / resolution);
  limits::checkGridShape(width, height, resolution, x0, y0, "generate: the map");
  info.width = static_cast<int>(width);
  info.height = static_cast<int>(height);
  grid_ = OccupancyGrid(info, fill);
}

template <class Inside>
void Canvas::fill(double x0, double y0, double x1, double y1, std::int8_t value, Inside inside) {
  const GridInfo& g = grid_.info;
  const int cx0 = std::max(0, g.worldToMapX(x0));
  const int cy0 = std::max(0, g.worldToMapY(y0));
  const int cx1 = std::min(g.width - 1, g.worldToMapX(x1));
  const int cy1 = std::min(g.height - 1, g.worldToMapY(y1));
  for (int my = cy0; my <= cy1; ++my) {
    for (int mx = cx0; mx <= cx1; ++mx) {
      if (inside(g.mapToWorldX(mx), g.mapToWorldY(my))) grid_.at(mx, my) = value;
    }
  }
}

void Canvas::rect(double x0, double y0, double x1, double y1, std::int8_t value) {
  fill(x0, y0, x1, y1, value,
       [&](double x, double y) { return x >= x0 && x < x1 && y >= y0 && y < y1; });
}

void Canvas::disc(Vec2 c, double r, std::int8_t value) {
  fill(c.x - r, c.y - r, c.x + r, c.y + r, value,
       [&](double x, double y) { return std::hypot(x - c.x, y - c.y) <= r; });
}

void Canvas::thickSegment(Vec2 a, Vec2 b, double width, std::int8_t value) {
  const double h = 0.5 * width;
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  fill(std::min(a.x, b.x) - h, std::min(a.y, b.y) - h, std::max(a.x, b.x) + h,
       std::max(a.y, b.y) + h, value, [&](double x, double y) {
         const double t =
             len2 > 0.0 ? std::clamp(((x - a.x) * dx + (y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
         return std::hypot(x - (a.x + t * dx), y - (a.y + t * dy)) <= h;
       });
}

void Canvas::convexPolygon(const std::vector<Vec2>& corners, std::int8_t value) {
  double x0 = corners[0].x, y0 = corners[0].y, x1 = x0, y1 = y0;
  for (const Vec2& c : corners)
    x0 = std::min(x0, c.x), y0 = std::min(y0, c.y), x1 = std::max(x1, c.x), y1 = std::max(y1, c.y);
  fill(x0, y0, x1, y1, value, [&](double x, double y) {
    bool left = false, right = false;
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const Vec2 a = corners[i];
      const Vec2 b = corners[(i + 1) % corners.size()];
      const double side = (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
      left |= side > 0.0;
      right |= side < 0.0;
    }
    return !(left && right);
  });
}

void Canvas::box(Pose2 c, double size_x, double size_y, std::int8_t value) {
  const double co = std::cos(c.theta);
  const double si = std::sin(c.theta);
  const double ex = 0.5 * (std::abs(co) * size_x + std::abs(si) * size_y);
  const double ey = 0.5 * (std::abs(si) * size_x + std::abs(co) * size_y);
  fill(c.x - ex, c.y - ey, c.x + ex, c.y + ey, value, [&](double x, double y) {
    const double lx = co * (x - c.x) + si * (y - c.y);
    const double ly = -si * (x - c.x) + co * (y - c.y);
    return std::abs(lx) <= 0.5 * size_x && std::abs(ly) <= 0.5 * size_y;
  });
}

}  // namespace mrpb::generators
