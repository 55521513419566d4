#include "gazebo_world.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <map>
#include <sstream>

#include <Eigen/Geometry>
#include <pugixml.hpp>

#include "mrpb/error.hpp"
#include "mrpb/input_limits.hpp"

namespace mrpb::scenario {
namespace {

// A tilt beyond this (|cos| of the angle between the shape axis and the vertical) makes the
// cross-section no longer a rectangle or a disc.
constexpr double kVerticalCos = 0.999;

struct Context {
  std::filesystem::path file;
  std::vector<std::string>* warnings;
};

std::vector<double> numbers(const Context& ctx, const pugi::xml_node& node) {
  std::istringstream in(node.child_value());
  std::vector<double> values;
  for (double v; in >> v;) values.push_back(v);
  if (!in.eof()) {
    throw Error(ctx.file.string() + ": <" + node.name() + "> at byte " +
                std::to_string(node.offset_debug()) + ": expected numbers, got '" +
                node.child_value() + "'");
  }
  return values;
}

// SDF <pose>: x y z roll pitch yaw (extra numbers are ignored with a warning, as Gazebo reads
// the first six).
Eigen::Isometry3d poseOf(const Context& ctx, const pugi::xml_node& parent) {
  pugi::xml_node node = parent.child("pose");
  if (!node) return Eigen::Isometry3d::Identity();
  std::vector<double> v = numbers(ctx, node);
  if (v.size() < 6) {
    throw Error(ctx.file.string() + ": <pose> at byte " + std::to_string(node.offset_debug()) +
                ": expected 6 numbers (x y z roll pitch yaw), got " + std::to_string(v.size()));
  }
  if (v.size() > 6) {
    ctx.warnings->push_back("<pose> at byte " + std::to_string(node.offset_debug()) + " has " +
                            std::to_string(v.size()) + " numbers; the first six are used");
  }
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(v[0], v[1], v[2]));
  t.rotate(Eigen::AngleAxisd(v[5], Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(v[4], Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(v[3], Eigen::Vector3d::UnitX()));
  return t;
}

// Models nest recursively; a world nesting deeper than any real one is refused before the
// recursion could exhaust the stack.
void checkDepth(const Context& ctx, const pugi::xml_node& model, int depth) {
  if (depth <= limits::kMaxModelDepth) return;
  throw Error(ctx.file.string() + ": <model> at byte " + std::to_string(model.offset_debug()) +
              ": nested more than " + std::to_string(limits::kMaxModelDepth) +
              " models deep (docs/input-limits.md)");
}

// A position of a waypoint, in the world frame, within the coordinate limit.
double coordinate(const Context& ctx, double v, const std::string& what) {
  return limits::checkedCoordinate(v, ctx.file.string() + ": " + what);
}

// Whether a shape at (x, y) with these extents can be drawn: finite, positive sizes. Its
// distance is not limited here: real worlds hold stray shapes (office01add has walls 27 km
// out) that the truth map's grid clips; only a grid made from the shapes is checked (boundsOf).
bool drawable(double x, double y, std::initializer_list<double> sizes) {
  bool ok = std::isfinite(x) && std::isfinite(y);
  for (double size : sizes) ok = ok && size > 0.0 && std::isfinite(size);
  return ok;
}

double number(const Context& ctx, const pugi::xml_node& node, double fallback) {
  if (!node) return fallback;
  std::vector<double> v = numbers(ctx, node);
  if (v.size() != 1) {
    throw Error(ctx.file.string() + ": <" + node.name() + "> at byte " +
                std::to_string(node.offset_debug()) + ": expected one number");
  }
  return v[0];
}

// World poses recorded in <state>, by "model" and "model/link" (nested models "a::b").
using PoseTable = std::map<std::string, Eigen::Isometry3d>;

void collectState(const Context& ctx, const pugi::xml_node& model, const std::string& prefix,
                  PoseTable& table, int depth = 1) {
  checkDepth(ctx, model, depth);
  const std::string name = prefix + model.attribute("name").as_string();
  if (model.child("pose")) table[name] = poseOf(ctx, model);
  for (pugi::xml_node link : model.children("link")) {
    if (link.child("pose"))
      table[name + "/" + link.attribute("name").as_string()] = poseOf(ctx, link);
  }
  for (pugi::xml_node sub : model.children("model"))
    collectState(ctx, sub, name + "::", table, depth + 1);
}

class ShapeCollector {
 public:
  ShapeCollector(const Context& ctx, const PoseTable& state, double plane_height, GazeboWorld& out)
      : ctx_(ctx), state_(state), plane_(plane_height), out_(out) {}

  void model(const pugi::xml_node& node, const Eigen::Isometry3d& parent, const std::string& prefix,
             int depth = 1) {
    checkDepth(ctx_, node, depth);
    const std::string name = prefix + node.attribute("name").as_string();
    auto it = state_.find(name);
    const Eigen::Isometry3d pose = it != state_.end() ? it->second : parent * poseOf(ctx_, node);
    for (pugi::xml_node link : node.children("link")) {
      const std::string link_name = name + "/" + link.attribute("name").as_string();
      auto lt = state_.find(link_name);
      const Eigen::Isometry3d link_pose =
          lt != state_.end() ? lt->second : pose * poseOf(ctx_, link);
      for (pugi::xml_node c : link.children("collision")) {
        collision(c, link_pose * poseOf(ctx_, c),
                  link_name + "/" + c.attribute("name").as_string());
      }
    }
    for (pugi::xml_node sub : node.children("model")) model(sub, pose, name + "::", depth + 1);
  }

 private:
  void collision(const pugi::xml_node& node, const Eigen::Isometry3d& pose,
                 const std::string& name) {
    pugi::xml_node geometry = node.child("geometry");
    if (pugi::xml_node box = geometry.child("box")) {
      std::vector<double> size = numbers(ctx_, box.child("size"));
      if (size.size() != 3)
        throw Error(ctx_.file.string() + ": " + name + ": <box><size> needs 3 numbers");
      const double x = pose.translation().x(), y = pose.translation().y();
      if (cut(pose, size[2], name) && placed(x, y, {size[0], size[1]}, name)) {
        const Eigen::Matrix3d r = pose.linear();
        out_.rectangles.push_back({name, {x, y, std::atan2(r(1, 0), r(0, 0))}, size[0], size[1]});
      }
    } else if (pugi::xml_node cyl = geometry.child("cylinder")) {
      const double radius = number(ctx_, cyl.child("radius"), 0.5);
      const double x = pose.translation().x(), y = pose.translation().y();
      if (cut(pose, number(ctx_, cyl.child("length"), 1.0), name) && placed(x, y, {radius}, name)) {
        out_.discs.push_back({name, {x, y}, radius});
      }
    } else if (geometry.child("mesh")) {
      out_.meshes.push_back(name + " (" + geometry.child("mesh").child_value("uri") + ")");
    } else if (!geometry.child("plane")) {
      out_.unsupported.push_back(name + ": geometry <" + geometry.first_child().name() + ">");
    }
  }

  bool placed(double x, double y, std::initializer_list<double> sizes, const std::string& name) {
    if (drawable(x, y, sizes)) return true;
    out_.unsupported.push_back(name + ": not drawable (not finite, or not a positive size)");
    return false;
  }

  // Whether a shape of the given height along its local z axis crosses the plane; tilted
  // shapes are recorded as unsupported.
  bool cut(const Eigen::Isometry3d& pose, double height, const std::string& name) {
    const double cos_tilt = std::abs(pose.linear()(2, 2));
    if (!std::isfinite(height) || !pose.matrix().allFinite()) {
      out_.unsupported.push_back(name + ": pose or height not finite");
      return false;
    }
    if (cos_tilt < kVerticalCos) {
      out_.unsupported.push_back(name + ": tilted");
      return false;
    }
    const double half = 0.5 * height * cos_tilt;
    const double z = pose.translation().z();
    if (plane_ < z - half || plane_ > z + half) {
      ++out_.shapes_off_plane;
      return false;
    }
    return true;
  }

  const Context& ctx_;
  const PoseTable& state_;
  double plane_;
  GazeboWorld& out_;
};

Pedestrian actorOf(const Context& ctx, const pugi::xml_node& actor, double radius) {
  Pedestrian p;
  p.name = actor.attribute("name").as_string();
  p.radius = radius;
  pugi::xml_node script = actor.child("script");
  p.loop = std::string_view(script.child_value("loop")) != "false" &&
           std::string_view(script.child_value("loop")) != "0";
  const double delay = number(ctx, script.child("delay_start"), 0.0);
  double offset = delay;
  for (pugi::xml_node trajectory : script.children("trajectory")) {
    double last = offset;
    for (pugi::xml_node wp : trajectory.children("waypoint")) {
      const Eigen::Isometry3d pose = poseOf(ctx, wp);
      last = offset + number(ctx, wp.child("time"), 0.0);
      const std::string what = "actor " + p.name + " waypoint";
      p.waypoints.push_back({last,
                             {coordinate(ctx, pose.translation().x(), what + " x"),
                              coordinate(ctx, pose.translation().y(), what + " y")}});
    }
    offset = last;
  }
  // A delayed start stands still at the first waypoint until the script begins.
  if (delay > 0.0 && !p.waypoints.empty())
    p.waypoints.insert(p.waypoints.begin(), {0.0, p.waypoints.front().position});
  return p;
}

}  // namespace

GazeboWorld readGazeboWorld(const std::filesystem::path& file, double plane_height,
                            double actor_radius) {
  pugi::xml_document doc;
  pugi::xml_parse_result parsed = doc.load_file(file.c_str());
  if (!parsed) {
    throw Error(file.string() + ": at byte " + std::to_string(parsed.offset) +
                ": not a readable XML (SDF) world: " + parsed.description());
  }
  pugi::xml_node world = doc.child("sdf").child("world");
  if (!world) throw Error(file.string() + ": expected <sdf><world>");
  GazeboWorld out;
  Context ctx{file, &out.warnings};
  PoseTable state;
  for (pugi::xml_node m : world.child("state").children("model")) collectState(ctx, m, "", state);
  ShapeCollector shapes(ctx, state, plane_height, out);
  for (pugi::xml_node m : world.children("model"))
    shapes.model(m, Eigen::Isometry3d::Identity(), "");
  for (pugi::xml_node a : world.children("actor")) {
    if (a.child("script").child("trajectory")) out.actors.push_back(actorOf(ctx, a, actor_radius));
  }
  return out;
}

namespace {

struct Box2 {
  double x0 = std::numeric_limits<double>::infinity();
  double y0 = std::numeric_limits<double>::infinity();
  double x1 = -std::numeric_limits<double>::infinity();
  double y1 = -std::numeric_limits<double>::infinity();
};

// Half extents of a rectangle's bounding box along the world axes.
Vec2 halfExtents(const WorldRectangle& r) {
  const double c = std::abs(std::cos(r.pose.theta));
  const double s = std::abs(std::sin(r.pose.theta));
  return {0.5 * (r.size_x * c + r.size_y * s), 0.5 * (r.size_x * s + r.size_y * c)};
}

template <class Inside>
void fill(OccupancyGrid& grid, double x0, double y0, double x1, double y1, Inside inside) {
  const GridInfo& g = grid.info;
  // Clamped in doubles: a shape far off a fine grid must not overflow an int.
  auto cell = [](double w, double origin, double resolution, int n) {
    return static_cast<int>(std::clamp(std::floor((w - origin) / resolution), -1.0, double(n)));
  };
  const int cx0 = std::max(0, cell(x0, g.origin_x, g.resolution, g.width));
  const int cy0 = std::max(0, cell(y0, g.origin_y, g.resolution, g.height));
  const int cx1 = std::min(g.width - 1, cell(x1, g.origin_x, g.resolution, g.width));
  const int cy1 = std::min(g.height - 1, cell(y1, g.origin_y, g.resolution, g.height));
  for (int my = cy0; my <= cy1; ++my) {
    for (int mx = cx0; mx <= cx1; ++mx) {
      if (inside(g.mapToWorldX(mx), g.mapToWorldY(my))) grid.at(mx, my) = kOccupancyOccupied;
    }
  }
}

}  // namespace

GridInfo boundsOf(const GazeboWorld& world, double resolution, double margin) {
  Box2 b;
  auto grow = [&](double x, double y, double hx, double hy) {
    b.x0 = std::min(b.x0, x - hx);
    b.y0 = std::min(b.y0, y - hy);
    b.x1 = std::max(b.x1, x + hx);
    b.y1 = std::max(b.y1, y + hy);
  };
  for (const WorldRectangle& r : world.rectangles) {
    const Vec2 h = halfExtents(r);
    grow(r.pose.x, r.pose.y, h.x, h.y);
  }
  for (const WorldDisc& d : world.discs) grow(d.centre.x, d.centre.y, d.radius, d.radius);
  for (const Pedestrian& p : world.actors) {
    for (const PedestrianWaypoint& w : p.waypoints)
      grow(w.position.x, w.position.y, p.radius, p.radius);
  }
  if (!(b.x0 <= b.x1)) b = {0.0, 0.0, 0.0, 0.0};
  GridInfo info;
  info.resolution = resolution;
  info.origin_x = std::floor((b.x0 - margin) / resolution) * resolution;
  info.origin_y = std::floor((b.y0 - margin) / resolution) * resolution;
  // In doubles first: shapes far apart at a fine resolution would overflow an int.
  const double width = std::ceil((b.x1 + margin - info.origin_x) / resolution);
  const double height = std::ceil((b.y1 + margin - info.origin_y) / resolution);
  limits::checkGridShape(width, height, resolution, info.origin_x, info.origin_y,
                         "the world's shapes");
  info.width = static_cast<int>(width);
  info.height = static_cast<int>(height);
  return info;
}

// A cell counts as occupied when its square overlaps the shape (separating axes), so walls
// thinner than a cell are not lost.
void rasterize(const GazeboWorld& world, OccupancyGrid& grid) {
  const double h = 0.5 * grid.info.resolution;
  for (const WorldRectangle& r : world.rectangles) {
    const Vec2 e = halfExtents(r);
    const double c = std::cos(r.pose.theta);
    const double s = std::sin(r.pose.theta);
    const double reach = h * (std::abs(c) + std::abs(s));
    fill(grid, r.pose.x - e.x - h, r.pose.y - e.y - h, r.pose.x + e.x + h, r.pose.y + e.y + h,
         [&](double x, double y) {
           const double dx = x - r.pose.x;
           const double dy = y - r.pose.y;
           return std::abs(c * dx + s * dy) <= 0.5 * r.size_x + reach &&
                  std::abs(-s * dx + c * dy) <= 0.5 * r.size_y + reach;
         });
  }
  for (const WorldDisc& d : world.discs) {
    fill(grid, d.centre.x - d.radius - h, d.centre.y - d.radius - h, d.centre.x + d.radius + h,
         d.centre.y + d.radius + h, [&](double x, double y) {
           const double dx = std::max(std::abs(x - d.centre.x) - h, 0.0);
           const double dy = std::max(std::abs(y - d.centre.y) - h, 0.0);
           return dx * dx + dy * dy <= d.radius * d.radius;
         });
  }
}

}  // namespace mrpb::scenario
