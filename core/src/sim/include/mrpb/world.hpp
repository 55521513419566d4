// The simulated world: ground truth of an episode. Box2D 2.4 holds the static geometry (the
// truth map's obstacle cells merged into rectangles), the robot (a dynamic disc driven as a
// differential drive) and the pedestrians (kinematic discs that follow their scripts exactly).
// Time advances in fixed steps; contacts of the robot become collision events.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "mrpb/geometry.hpp"
#include "mrpb/grid.hpp"
#include "mrpb/obstacle_cells.hpp"
#include "mrpb/pedestrian.hpp"
#include "mrpb/planner.h"

namespace mrpb {

// m: Box2D's linear slop (b2_linearSlop), the depth its contact and time-of-impact solvers let
// shapes overlap or stay apart by. A contact begins within this of where the robot's disc
// touches the obstacle squares (their corners are rounded by less: the boxes are shrunk by
// Box2D's polygon skin, 2 slops, which rounds them by 2 slops x (sqrt 2 - 1)).
inline constexpr double kContactSlop = 0.005;

// Differential-drive robot with a circular footprint (paper, Table I).
struct RobotDef {
  double radius = MRPB_PAPER_ROBOT_RADIUS;          // m
  double v_min = MRPB_PAPER_ROBOT_MIN_VX;           // m/s
  double v_max = MRPB_PAPER_ROBOT_MAX_VX;           // m/s
  double omega_max = MRPB_PAPER_ROBOT_MAX_OMEGA;    // rad/s, |omega| <= omega_max
  double acc_linear = MRPB_PAPER_ROBOT_ACC_VX;      // m/s^2, |dv/dt| <= acc_linear
  double acc_angular = MRPB_PAPER_ROBOT_ACC_OMEGA;  // rad/s^2, |domega/dt| <= acc_angular
};

struct WorldDef {
  // Ground truth; obstacle cells as isObstacleCell(). Only its geometry (info) is read when
  // `obstacles` is given.
  OccupancyGrid truth;
  // The truth's obstacle cells as mergeObstacleCells() gives them, from whoever builds many
  // worlds on one map (an EpisodeScene); null: the World merges them itself.
  std::shared_ptr<const std::vector<CellRect>> obstacles;
  std::vector<Pedestrian> pedestrians;  // scripts in the map frame, time 0 = episode start
  RobotDef robot;
  Pose2 start;              // robot pose at time 0, at rest
  double time_step = 0.01;  // s per step
};

// A pedestrian's disc at the current time (from its script: exact, never drifted).
struct PedestrianState {
  Vec2 position;  // m, map frame
  Vec2 velocity;  // m/s, map frame
  double radius = 0.0;
};

struct CollisionEvent {
  enum class Kind { kStatic, kPedestrian };
  double time = 0.0;  // s: start of the step whose contact test found the touch
  Kind kind = Kind::kStatic;
  int pedestrian = -1;  // index into WorldDef::pedestrians for kPedestrian, else -1
  Vec2 point;           // m, map frame: the contact point
};

class World {
 public:
  // Throws mrpb::Error on an invalid definition (limits, time step, pedestrian scripts).
  explicit World(WorldDef def);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // The velocity the drive moves toward from the next step on (clamped to the limits there).
  // Throws mrpb::Error on NaN or infinity: the host validates a planner's output first.
  void setCommand(const Twist2& command);
  // One fixed step: the drive's (v, omega) moves toward the command by at most acc * dt,
  // pedestrians move along their scripts, Box2D integrates and resolves contacts.
  void step();
  // Whole steps covering `seconds` (throws mrpb::Error if it is not a multiple of time_step).
  void advance(double seconds);

  double time() const;
  // Box2D's pose, computed in float (about 1e-6 m at 20 m from the origin); theta in [-pi, pi).
  Pose2 robotPose() const;
  Twist2 robotVelocity() const;  // the drive's body-frame (v, omega), before contact response
  // One event each time a contact of the robot begins: a robot that stays pressed against one
  // wall rectangle gives one event, sliding on to the next rectangle another.
  const std::vector<CollisionEvent>& collisions() const;
  const std::vector<PedestrianState>& pedestrianStates() const;
  const WorldDef& def() const;
  std::size_t staticRectangleCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mrpb
