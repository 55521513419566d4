// One closed-loop episode (docs/architecture.md, "One episode, as data flows"): the world
// steps at a fixed rate, the laser feeds a rolling local costmap and the global costmap, the global
// planner replans at a set rate, and the planner is called (and timed) once per control period.
// Simulated time never depends on wall-clock time: the same definition, seed and planner give
// the same trajectory bit for bit (only the compute times c_i vary).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mrpb/costmap.hpp"
#include "mrpb/episode_log.hpp"
#include "mrpb/episode_result.hpp"
#include "mrpb/episode_scene.hpp"
#include "mrpb/global_planner.hpp"
#include "mrpb/laser.hpp"
#include "mrpb/metrics.hpp"
#include "mrpb/planner.h"
#include "mrpb/planner_instance.hpp"
#include "mrpb/reference_path.hpp"
#include "mrpb/world.hpp"

namespace mrpb {

// move_base's supervision as MRPB's move_base_benchmark.launch ran it: a planner that finds no
// command for controller_patience, or a global planner that finds no plan for planner_patience
// while planning, sets off the next recovery behaviour; a valid command resets the sequence; when
// none is left, the goal is aborted. The host's progress rule stays the outer limit, with its
// own timeout (no_progress_timeout), long enough for the recoveries to run.
struct SupervisionDef {
  using Recovery = mrpb::Recovery;
  bool enabled = false;
  double controller_patience = 15.0;  // s
  double planner_patience = 5.0;      // s
  std::vector<Recovery> recoveries = {Recovery::kConservativeReset, Recovery::kRotate,
                                      Recovery::kAggressiveReset};
  // m, side of the square around the robot whose laser obstacles a reset keeps; an aggressive
  // reset of 0 keeps 4 x the robot's radius (move_base's 4 x circumscribed radius).
  double conservative_reset_distance = 3.0;
  double aggressive_reset_distance = 0.0;
  double rotate_min_velocity = 0.4;   // rad/s, rotate_recovery's min_in_place_rotational_vel
  double no_progress_timeout = 60.0;  // s, the outer limit while supervised
};

// White Gaussian noise, seeded by the episode seed, on what the planner stack sees: each laser
// range, and the pose and velocity of each control period (localisation and odometry); the
// world itself is exact. All zero (the default): no noise, and no random numbers drawn.
struct NoiseDef {
  double laser_range = 0.0;  // m, sigma per beam (ranges stay within the laser's limits)
  double pose_xy = 0.0;      // m, sigma per axis
  double pose_yaw = 0.0;     // rad
  double velocity = 0.0;     // m/s, on v
  double omega = 0.0;        // rad/s
  bool any() const {
    return laser_range > 0.0 || pose_xy > 0.0 || pose_yaw > 0.0 || velocity > 0.0 || omega > 0.0;
  }
};

// When a plan() call's command takes effect. With latency L, the command computed from the
// observation at t is applied at t + L and the previous command holds meanwhile; when L exceeds
// the control period, the periods it spans are skipped (no call), as a controller thread that is
// still busy would. kNone (the default) applies it at once, as MRPB's simulation did.
// kScaled is kFixed with L = factor x the planner configuration's median plan() time from
// `mrpb bench` (the suite resolves `seconds` from its database before anything runs).
struct LatencyDef {
  enum class Kind { kNone, kFixed, kMeasured, kScaled };
  Kind kind = Kind::kNone;
  double seconds = 0.0;    // kFixed, kScaled: L; kMeasured uses each call's own wall-clock time
                           // (not deterministic)
  double factor = 0.0;     // kScaled: K
  double median_ms = 0.0;  // kScaled: the benchmark median L was scaled from
};

struct EpisodeDef {
  // Ground-truth geometry (obstacle: occupancy >= 100). May be left without cells when `scene`
  // is given: the scene's map is then the truth.
  OccupancyGrid truth;
  OccupancyGrid prior;  // the map the planner stack is given (may have unknown areas)
  // What the episode derives from the truth, built by whoever runs many episodes on it; null:
  // the episode builds its own. Where `truth` has cells, they must be the scene's
  // (runEpisode checks).
  std::shared_ptr<const EpisodeScene> scene;
  std::vector<Pedestrian> pedestrians;
  Pose2 start;
  Pose2 goal;

  RobotDef robot;
  // m, the disc the planner stack plans with: the costmaps' footprint and the planners'
  // mrpb_robot.radius (MRPB's files plan with 0.25 m for a 0.17 m robot); 0 = robot.radius.
  double footprint_radius = 0.0;
  LaserDef laser;
  CostmapDef local_costmap = CostmapDef::local();
  CostmapDef global_costmap = CostmapDef::global();  // at the prior's resolution
  GlobalPlannerDef global_planner;
  MetricsDef metrics;

  double sim_step = 0.01;                             // s, world step
  double control_period = MRPB_PAPER_CONTROL_PERIOD;  // s between plan() calls
  double replan_period = 1.0;                         // s between global plans
  double global_costmap_period = 1.0;  // s between global costmap updates (MRPB: 1 Hz)
  double time_limit = 0.0;             // s; 0 = 4 x shortest path / max speed + 30 s
  double no_progress_timeout = 15.0;   // s
  double goal_xy_tolerance = 0.2;      // m
  double goal_yaw_tolerance = 0.1;     // rad
  // Hand the planner the pedestrians' true discs and velocities as moving obstacles. Off by
  // default, as in MRPB, where planners saw pedestrians only through the laser.
  bool track_pedestrians = false;
  SupervisionDef supervision;
  NoiseDef noise;
  LatencyDef latency;
  std::uint64_t seed = 1;

  // `truth`, or the scene's map where `truth` was left without cells.
  const OccupancyGrid& groundTruth() const {
    return truth.data.empty() && scene ? scene->truth() : truth;
  }
};

// What the planner was shown and answered at one call; for recorders and debuggers.
struct CallView {
  const mrpb_observation& observation;
  std::span<const mrpb_pose2> new_global_path;  // non-empty when set_global_path preceded
  const mrpb_command& command;
  std::span<const PedestrianState> pedestrians;  // the truth at the call, for viewers
  int status;                                    // what plan() returned
};

struct EpisodeHooks {
  std::function<void(const CallView&)> on_call;  // after each plan()
  // When a log row is final (its d_min and travel summed up to the next call): before the next
  // plan() and at the end. With its plan() status. For logs that must survive a crash.
  std::function<void(const LogRow&, int status)> on_row;
};

// Runs one episode with `planner` (reset with def.seed first). Throws mrpb::Error only for an
// invalid definition (e.g. start or goal off the map); every planner failure is an outcome.
EpisodeResult runEpisode(const EpisodeDef& def, PlannerInstance& planner,
                         const EpisodeHooks& hooks = {});

// The plugin-facing robot description of an episode: its limits, control period and footprint.
mrpb_robot toPluginRobot(const EpisodeDef& def);

}  // namespace mrpb
