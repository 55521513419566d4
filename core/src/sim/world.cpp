#include "mrpb/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "mrpb/error.hpp"

// Box2D 2.4 times every phase of every step for b2World::GetProfile, unconditionally. On
// virtual machines (kvm-clock) each clock read costs ~50 ns and the ~19 reads per step were
// three quarters of a step's cost. Nothing here reads the profile, so these definitions
// replace the library's timer (the executable's symbols take precedence over the shared
// library's, which calls them through its PLT); GetProfile() then reports zeros. A Box2D that
// would keep its own timer (static, or linked -Bsymbolic) fails the configure-time check in
// cmake/CheckBox2DTimerOverride.cmake instead of silently losing the speed.
b2Timer::b2Timer() {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }

namespace mrpb {

static_assert(static_cast<float>(kContactSlop) == b2_linearSlop,
              "world.hpp's kContactSlop must be Box2D's b2_linearSlop");

namespace {

// Fixture tags in b2FixtureUserData::pointer: which body a contact involves.
constexpr std::uintptr_t kTagStatic = 0;
constexpr std::uintptr_t kTagRobot = 1;
constexpr std::uintptr_t kTagFirstPedestrian = 2;

void require(bool ok, const std::string& what) {
  if (!ok) throw Error("world definition: " + what);
}

void validate(const WorldDef& d) {
  const RobotDef& r = d.robot;
  require(std::isfinite(d.time_step) && d.time_step > 0.0, "time_step must be > 0 s");
  require(r.radius > 0.0, "robot.radius must be > 0 m");
  require(r.v_min <= 0.0 && r.v_max >= 0.0, "robot needs v_min <= 0 <= v_max");
  require(r.omega_max >= 0.0, "robot.omega_max must be >= 0");
  require(r.acc_linear > 0.0 && r.acc_angular > 0.0, "robot accelerations must be > 0");
  require(d.truth.info.resolution > 0.0, "truth.resolution must be > 0 m");
  require(d.obstacles || d.truth.data.size() == d.truth.info.size(),
          "truth data size must be width * height");
  for (const Pedestrian& p : d.pedestrians) {
    const std::string who = "pedestrian '" + p.name + "': ";
    require(p.radius > 0.0, who + "radius must be > 0 m");
    require(!p.waypoints.empty(), who + "needs at least one waypoint");
    require(p.waypoints.front().time >= 0.0, who + "waypoint times must be >= 0 s");
    for (std::size_t i = 1; i < p.waypoints.size(); ++i) {
      require(p.waypoints[i].time > p.waypoints[i - 1].time,
              who + "waypoint times must increase strictly (waypoint " + std::to_string(i) + ")");
    }
  }
}

// Moves `value` toward `target` by at most `max_change`.
double approach(double value, double target, double max_change) {
  return value + std::clamp(target - value, -max_change, max_change);
}

// True when a looping script restarts (jumps back to its first waypoint) within (t0, t1].
bool scriptRestarts(const Pedestrian& p, double t0, double t1) {
  if (!p.loop || p.waypoints.size() < 2 || t1 < p.waypoints.front().time) return false;
  const double start = p.waypoints.front().time;
  const double period = p.waypoints.back().time - start;
  return std::floor((t1 - start) / period) != std::floor(std::max(t0 - start, 0.0) / period);
}

b2Vec2 toB2(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }

}  // namespace

struct World::Impl : b2ContactListener {
  WorldDef def;
  std::size_t rect_count = 0;
  std::int64_t steps = 0;
  Twist2 command;
  Twist2 drive;
  std::vector<CollisionEvent> collisions;
  std::vector<PedestrianState> pedestrians;
  b2World world{b2Vec2(0.0f, 0.0f)};
  b2Body* robot = nullptr;
  std::vector<b2Body*> pedestrian_bodies;

  explicit Impl(WorldDef d) : def(std::move(d)) {
    validate(def);
    world.SetContactListener(this);
    addStaticGeometry();
    addRobot();
    for (std::size_t i = 0; i < def.pedestrians.size(); ++i) addPedestrian(i);
    initPedestrianStates();
  }

  double time() const { return static_cast<double>(steps) * def.time_step; }

  void addStaticGeometry() {
    const GridInfo& g = def.truth.info;
    const std::vector<CellRect> merged =
        def.obstacles ? std::vector<CellRect>{} : mergeObstacleCells(def.truth);
    const std::vector<CellRect>& rects = def.obstacles ? *def.obstacles : merged;
    rect_count = rects.size();
    b2BodyDef body_def;  // static at the origin
    b2Body* body = world.CreateBody(&body_def);
    // Box2D pads polygons with a skin of b2_polygonRadius: shrink the boxes by it so that the
    // collision surface is the cells' boundary (cells under 2 cm keep half their size and are
    // padded by the rest of the skin).
    const double skin = std::min<double>(b2_polygonRadius, 0.25 * g.resolution);
    for (const CellRect& r : rects) {
      const double hx = 0.5 * r.width * g.resolution;
      const double hy = 0.5 * r.height * g.resolution;
      const Vec2 centre{g.origin_x + r.x * g.resolution + hx, g.origin_y + r.y * g.resolution + hy};
      b2PolygonShape box;
      box.SetAsBox(static_cast<float>(hx - skin), static_cast<float>(hy - skin), toB2(centre),
                   0.0f);
      b2FixtureDef fixture;
      fixture.shape = &box;
      fixture.friction = 0.0f;
      fixture.userData.pointer = kTagStatic;
      body->CreateFixture(&fixture);
    }
  }

  void addRobot() {
    b2BodyDef body_def;
    body_def.type = b2_dynamicBody;
    body_def.position = toB2({def.start.x, def.start.y});
    body_def.angle = static_cast<float>(def.start.theta);
    body_def.allowSleep = false;
    robot = world.CreateBody(&body_def);
    b2CircleShape disc;
    disc.m_radius = static_cast<float>(def.robot.radius);
    b2FixtureDef fixture;
    fixture.shape = &disc;
    fixture.density = 1.0f;
    fixture.friction = 0.0f;
    fixture.userData.pointer = kTagRobot;
    robot->CreateFixture(&fixture);
  }

  void addPedestrian(std::size_t i) {
    const Pedestrian& p = def.pedestrians[i];
    b2BodyDef body_def;
    body_def.type = b2_kinematicBody;
    body_def.position = toB2(p.positionAt(0.0));
    body_def.allowSleep = false;
    b2Body* body = world.CreateBody(&body_def);
    b2CircleShape disc;
    disc.m_radius = static_cast<float>(p.radius);
    b2FixtureDef fixture;
    fixture.shape = &disc;
    fixture.userData.pointer = kTagFirstPedestrian + i;
    body->CreateFixture(&fixture);
    pedestrian_bodies.push_back(body);
  }

  void initPedestrianStates() {
    for (const Pedestrian& p : def.pedestrians) {
      pedestrians.push_back({p.positionAt(0.0), p.velocityAt(0.0), p.radius});
    }
  }

  void driveRobot() {
    const RobotDef& r = def.robot;
    const double dt = def.time_step;
    const double v = std::clamp(command.v, r.v_min, r.v_max);
    const double omega = std::clamp(command.omega, -r.omega_max, r.omega_max);
    drive.v = approach(drive.v, v, r.acc_linear * dt);
    drive.omega = approach(drive.omega, omega, r.acc_angular * dt);
    const double heading = robot->GetAngle();
    robot->SetLinearVelocity(toB2({drive.v * std::cos(heading), drive.v * std::sin(heading)}));
    robot->SetAngularVelocity(static_cast<float>(drive.omega));
  }

  // Velocities that land each pedestrian where its script says at the end of the step (the
  // states then hold that end); a script restart is a teleport, not a sweep through the scene.
  void drivePedestrians(double t0, double t1) {
    const double dt = def.time_step;
    for (std::size_t i = 0; i < pedestrian_bodies.size(); ++i) {
      const Pedestrian& p = def.pedestrians[i];
      b2Body* body = pedestrian_bodies[i];
      const Vec2 target = p.positionAt(t1);
      pedestrians[i] = {target, p.velocityAt(t1), p.radius};
      if (scriptRestarts(p, t0, t1)) {
        body->SetTransform(toB2(target), 0.0f);
        body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
        continue;
      }
      const b2Vec2 now = body->GetPosition();
      body->SetLinearVelocity(toB2({(target.x - now.x) / dt, (target.y - now.y) / dt}));
    }
  }

  void step() {
    const double t0 = time();
    const double t1 = static_cast<double>(steps + 1) * def.time_step;
    driveRobot();
    drivePedestrians(t0, t1);
    world.Step(static_cast<float>(def.time_step), 8, 3);
    ++steps;
  }

  void BeginContact(b2Contact* contact) override {
    std::uintptr_t a = contact->GetFixtureA()->GetUserData().pointer;
    std::uintptr_t b = contact->GetFixtureB()->GetUserData().pointer;
    if (b == kTagRobot) std::swap(a, b);
    if (a != kTagRobot) return;
    b2WorldManifold manifold;
    contact->GetWorldManifold(&manifold);
    CollisionEvent e;
    // Box2D tests contacts at the start of the step, on the positions the last step produced.
    e.time = time();
    e.point = {manifold.points[0].x, manifold.points[0].y};
    if (b != kTagStatic) {
      e.kind = CollisionEvent::Kind::kPedestrian;
      e.pedestrian = static_cast<int>(b - kTagFirstPedestrian);
    }
    collisions.push_back(e);
  }
};

World::World(WorldDef def) : impl_(std::make_unique<Impl>(std::move(def))) {}
World::~World() = default;

void World::setCommand(const Twist2& command) {
  if (!std::isfinite(command.v) || !std::isfinite(command.omega)) {
    throw Error("World::setCommand: the command (v, omega) must be finite");
  }
  impl_->command = command;
}
void World::step() { impl_->step(); }

void World::advance(double seconds) {
  const double dt = impl_->def.time_step;
  const double n = std::round(seconds / dt);
  if (!(n >= 0.0) || std::abs(n * dt - seconds) > 1e-9 * std::max(1.0, std::abs(seconds))) {
    throw Error("World::advance: " + std::to_string(seconds) +
                " s is not a non-negative whole number of " + std::to_string(dt) + " s steps");
  }
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) impl_->step();
}

double World::time() const { return impl_->time(); }

Pose2 World::robotPose() const {
  const b2Vec2 p = impl_->robot->GetPosition();
  return {p.x, p.y, normalizeAngle(impl_->robot->GetAngle())};
}

Twist2 World::robotVelocity() const { return impl_->drive; }
const std::vector<CollisionEvent>& World::collisions() const { return impl_->collisions; }
const std::vector<PedestrianState>& World::pedestrianStates() const { return impl_->pedestrians; }
const WorldDef& World::def() const { return impl_->def; }
std::size_t World::staticRectangleCount() const { return impl_->rect_count; }

}  // namespace mrpb
