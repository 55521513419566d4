// Floor plans: blocks of rooms between corridors, split by binary space partition, every
// partition wall with a door and every room on a corridor with a door to it; furniture that
// keeps the floor passable. Office and mall differ in sizes and corridor layout.
#include <algorithm>
#include <cmath>

#include "layout.hpp"
#include "reachability.hpp"

namespace mrpb::generators {
namespace {

constexpr double kWall = 0.2;  // m

struct FloorPlanDef {
  double width = 30.0;
  double height = 22.0;
  std::vector<Rect> corridors;
  std::vector<Rect> blocks;  // areas split into rooms; their walls lie on their border
  double min_room = 3.5;     // m
  double door = 1.0;         // m
  int furniture_per_room = 2;
  Vec2 furniture_size{1.4, 0.7};  // m, desks or shelves
  std::vector<Vec2> pillars;      // 0.5 m square columns
  std::vector<Segment> lanes;
  bool dense = false;  // family-house clutter: tables on legs, chairs, stools, sofas
};

struct Door {
  Rect opening;
};

// Whether the side of `block` at the given edge faces a corridor (not the outer wall).
bool facesCorridor(const Rect& side, const FloorPlanDef& fp) {
  for (const Rect& c : fp.corridors) {
    const bool overlap_x = side.x0 < c.x1 && side.x1 > c.x0;
    const bool overlap_y = side.y0 < c.y1 && side.y1 > c.y0;
    if (overlap_x && overlap_y) return true;
  }
  return false;
}

class Planner {
 public:
  Planner(const FloorPlanDef& fp, Canvas& canvas, Rng& rng) : fp_(fp), canvas_(canvas), rng_(rng) {}

  void block(const Rect& b) {
    wallBox(b);
    split(b);
  }
  void carveDoors() {
    for (const Door& d : doors_)
      canvas_.rect(d.opening.x0, d.opening.y0, d.opening.x1, d.opening.y1, kOccupancyFree);
  }
  const std::vector<Rect>& rooms() const { return rooms_; }

 private:
  void wallBox(const Rect& b) {
    canvas_.rect(b.x0, b.y0, b.x1, b.y0 + kWall, kOccupancyOccupied);
    canvas_.rect(b.x0, b.y1 - kWall, b.x1, b.y1, kOccupancyOccupied);
    canvas_.rect(b.x0, b.y0, b.x0 + kWall, b.y1, kOccupancyOccupied);
    canvas_.rect(b.x1 - kWall, b.y0, b.x1, b.y1, kOccupancyOccupied);
  }

  // A door somewhere along [lo, hi] of a wall at `at` (vertical wall when along_y).
  void door(double lo, double hi, double at, bool along_y) {
    const double span = hi - lo - fp_.door - 2 * kWall;
    if (span <= 0.0) return;
    const double s = lo + kWall + rng_.uniform(0.0, span);
    const double e = 2 * kWall;  // cut through a wall of either side of the line
    doors_.push_back(
        {along_y ? Rect{at - e, s, at + e, s + fp_.door} : Rect{s, at - e, s + fp_.door, at + e}});
  }

  void split(const Rect& r) {
    const double w = r.x1 - r.x0;
    const double h = r.y1 - r.y0;
    const bool vertical = w >= h;  // split the longer side
    const double len = vertical ? w : h;
    if (len < 2 * fp_.min_room) {
      leaf(r);
      return;
    }
    const double at = (vertical ? r.x0 : r.y0) + rng_.uniform(fp_.min_room, len - fp_.min_room);
    if (vertical) {
      canvas_.rect(at - kWall / 2, r.y0, at + kWall / 2, r.y1, kOccupancyOccupied);
      door(r.y0, r.y1, at, true);
      split({r.x0, r.y0, at, r.y1});
      split({at, r.y0, r.x1, r.y1});
    } else {
      canvas_.rect(r.x0, at - kWall / 2, r.x1, at + kWall / 2, kOccupancyOccupied);
      door(r.x0, r.x1, at, false);
      split({r.x0, r.y0, r.x1, at});
      split({r.x0, at, r.x1, r.y1});
    }
  }

  // A room gets a door on one of its sides that face a corridor.
  void leaf(const Rect& r) {
    rooms_.push_back(r);
    const double m = 0.5;  // look this far outside the side for a corridor
    const Rect sides[4] = {{r.x0, r.y0 - m, r.x1, r.y0},
                           {r.x0, r.y1, r.x1, r.y1 + m},
                           {r.x0 - m, r.y0, r.x0, r.y1},
                           {r.x1, r.y0, r.x1 + m, r.y1}};
    std::vector<int> open;
    for (int i = 0; i < 4; ++i) {
      if (facesCorridor(sides[i], fp_)) open.push_back(i);
    }
    if (open.empty()) return;
    const int i = open[static_cast<std::size_t>(rng_.below(static_cast<int>(open.size())))];
    if (i < 2) {
      door(r.x0, r.x1, i == 0 ? r.y0 + kWall / 2 : r.y1 - kWall / 2, false);
    } else {
      door(r.y0, r.y1, i == 2 ? r.x0 + kWall / 2 : r.x1 - kWall / 2, true);
    }
  }

  const FloorPlanDef& fp_;
  Canvas& canvas_;
  Rng& rng_;
  std::vector<Door> doors_;
  std::vector<Rect> rooms_;
};

void furnish(const FloorPlanDef& fp, const std::vector<Rect>& rooms, double robot_radius,
             Canvas& canvas, Rng& rng) {
  Clearance clearance(canvas.grid(), robot_radius + 0.1);
  for (const Rect& room : rooms) {
    for (int k = 0; k < fp.furniture_per_room; ++k) {
      const double inset = 0.6;
      if (room.x1 - room.x0 < 2 * inset + fp.furniture_size.x ||
          room.y1 - room.y0 < 2 * inset + fp.furniture_size.x)
        continue;
      const Pose2 at{rng.uniform(room.x0 + inset + 0.5 * fp.furniture_size.x,
                                 room.x1 - inset - 0.5 * fp.furniture_size.x),
                     rng.uniform(room.y0 + inset + 0.5 * fp.furniture_size.x,
                                 room.y1 - inset - 0.5 * fp.furniture_size.x),
                     rng.chance(0.5) ? 0.0 : 1.5707963267948966};
      placeKeepingConnected(canvas, clearance, [&](Canvas& c) {
        c.box(at, fp.furniture_size.x, fp.furniture_size.y, kOccupancyOccupied);
      });
    }
  }
}

// Clutter of a lived-in house; objects that would cut the floor apart are left out. The passages
// left open are at least 2 x (radius + 0.15) = 0.64 m for MRPB's robot: the narrowest gaps on
// MRPB's own house tests (room02, office01add) measure 0.65-0.85 m (docs/scenarios.md).
void furnishDense(const std::vector<Rect>& rooms, double robot_radius, Canvas& canvas, Rng& rng) {
  Clearance clearance(canvas.grid(), robot_radius + 0.15);
  for (const Rect& room : rooms) {
    const double in = kWall + 0.3;
    auto spot = [&] {
      return Vec2{rng.uniform(room.x0 + in, room.x1 - in), rng.uniform(room.y0 + in, room.y1 - in)};
    };
    const Vec2 t = spot();  // a table: only its legs cut the laser plane
    const double tw = rng.uniform(0.8, 1.4);
    const double td = rng.uniform(0.6, 0.9);
    placeKeepingConnected(canvas, clearance, [&](Canvas& c) {
      for (double sx : {-1.0, 1.0}) {
        for (double sy : {-1.0, 1.0})
          c.disc({t.x + sx * tw / 2, t.y + sy * td / 2}, 0.04, kOccupancyOccupied);
      }
    });
    for (int k = 0; k < 3; ++k) {
      const Vec2 p = spot();
      placeKeepingConnected(canvas, clearance, [&](Canvas& c) {
        c.box({p.x, p.y, rng.uniform(0, 3.14)}, 0.45, 0.45, kOccupancyOccupied);
      });
    }
    for (int k = 0; k < 2; ++k) {
      const Vec2 p = spot();
      placeKeepingConnected(canvas, clearance,
                            [&](Canvas& c) { c.disc(p, 0.18, kOccupancyOccupied); });
    }
    const Vec2 p = spot();
    placeKeepingConnected(canvas, clearance, [&](Canvas& c) {
      c.box({p.x, p.y, rng.chance(0.5) ? 0.0 : 1.5707963267948966}, rng.uniform(1.4, 2.0), 0.8,
            kOccupancyOccupied);
    });
  }
}

Layout build(const FloorPlanDef& fp, const GenerateDef& def, Rng& rng) {
  const double w = fp.width / 2;
  const double h = fp.height / 2;
  Canvas canvas(-w, -h, w, h, def.resolution, kOccupancyFree);
  Planner planner(fp, canvas, rng);
  for (const Rect& b : fp.blocks) planner.block(b);
  for (const Vec2& p : fp.pillars)
    canvas.rect(p.x - 0.25, p.y - 0.25, p.x + 0.25, p.y + 0.25, kOccupancyOccupied);
  planner.carveDoors();
  // The outer wall last: no door leads outside.
  canvas.rect(-w, -h, w, -h + kWall, kOccupancyOccupied);
  canvas.rect(-w, h - kWall, w, h, kOccupancyOccupied);
  canvas.rect(-w, -h, -w + kWall, h, kOccupancyOccupied);
  canvas.rect(w - kWall, -h, w, h, kOccupancyOccupied);
  if (fp.dense) {
    furnishDense(planner.rooms(), def.robot_radius, canvas, rng);
  } else {
    furnish(fp, planner.rooms(), def.robot_radius, canvas, rng);
  }
  Layout layout;
  layout.map = std::move(canvas.grid());
  layout.lanes = fp.lanes;
  return layout;
}

double sizeOr(double v, double fallback) { return v > 0.0 ? v : fallback; }

}  // namespace

// A main corridor across the floor and two crossing ones, offices on both sides.
Layout makeOffice(const GenerateDef& def, Rng& rng) {
  FloorPlanDef fp;
  fp.width = sizeOr(def.width, 30.0);
  fp.height = sizeOr(def.height, 22.0);
  const double w = fp.width / 2;
  const double h = fp.height / 2;
  const double cx = fp.width / 5;  // crossing corridors at +-cx, 1.8 m wide
  fp.corridors = {{-w, -1.0, w, 1.0}, {-cx - 0.9, -h, -cx + 0.9, h}, {cx - 0.9, -h, cx + 0.9, h}};
  for (const auto& [y0, y1] : {std::pair{-h, -1.0}, std::pair{1.0, h}}) {
    fp.blocks.push_back({-w, y0, -cx - 0.9, y1});
    fp.blocks.push_back({-cx + 0.9, y0, cx - 0.9, y1});
    fp.blocks.push_back({cx + 0.9, y0, w, y1});
  }
  fp.lanes = {{{-w + 1.0, 0.4}, {w - 1.0, 0.4}},
              {{cx - 0.3, -h + 1.0}, {cx - 0.3, h - 1.0}},
              {{-cx + 0.3, h - 1.0}, {-cx + 0.3, -h + 1.0}}};
  Layout layout = build(fp, def, rng);
  layout.description = "Office floor, " + std::to_string(static_cast<int>(fp.width)) + " x " +
                       std::to_string(static_cast<int>(fp.height)) +
                       " m: offices along a 2 m main corridor and two 1.8 m crossing corridors";
  return layout;
}

// A T of 4 m wide galleries with columns, shops with wide openings around it.
Layout makeMall(const GenerateDef& def, Rng& rng) {
  FloorPlanDef fp;
  fp.width = sizeOr(def.width, 34.0);
  fp.height = sizeOr(def.height, 34.0);
  const double w = fp.width / 2;
  const double h = fp.height / 2;
  const double ty0 = h / 4;
  const double ty1 = ty0 + 4.0;
  fp.corridors = {{-w, ty0, w, ty1}, {-2.0, -h, 2.0, ty0}};
  fp.blocks = {{-w, ty1, w, h}, {-w, -h, -2.0, ty0}, {2.0, -h, w, ty0}};
  fp.min_room = 5.0;
  fp.door = 2.0;
  fp.furniture_per_room = 3;
  fp.furniture_size = {2.0, 0.5};
  for (double x = -w + 4.0; x < w - 3.0; x += 6.0) {
    fp.pillars.push_back({x, ty0 + 0.6});
    fp.pillars.push_back({x, ty1 - 0.6});
  }
  for (double y = -h + 4.0; y < ty0 - 1.0; y += 6.0) {
    fp.pillars.push_back({-1.4, y});
    fp.pillars.push_back({1.4, y});
  }
  const double mid = 0.5 * (ty0 + ty1);
  fp.lanes = {{{-w + 1.5, mid + 0.5}, {w - 1.5, mid + 0.5}}, {{-0.3, mid - 0.5}, {-0.3, -h + 1.5}}};
  Layout layout = build(fp, def, rng);
  layout.description = "Shopping mall, " + std::to_string(static_cast<int>(fp.width)) + " x " +
                       std::to_string(static_cast<int>(fp.height)) +
                       " m: shops around a T of 4 m galleries with columns";
  return layout;
}

// A family house: a few rooms through doors, densely furnished.
Layout makeHouse(const GenerateDef& def, Rng& rng) {
  FloorPlanDef fp;
  fp.width = sizeOr(def.width, 12.0);
  fp.height = sizeOr(def.height, 10.0);
  fp.blocks = {{-fp.width / 2, -fp.height / 2, fp.width / 2, fp.height / 2}};
  fp.min_room = 3.0;
  fp.door = 0.9;
  fp.dense = true;
  Layout layout = build(fp, def, rng);
  layout.description = "Family house, " + std::to_string(static_cast<int>(fp.width)) + " x " +
                       std::to_string(static_cast<int>(fp.height)) +
                       " m: rooms with tables on legs, chairs, stools and sofas";
  return layout;
}

}  // namespace mrpb::generators
