// One geometric OMPL query in the local window: from the robot pose to a local goal, in SE2,
// Reeds-Shepp or Dubins space, with a planner and an objective chosen by name.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mrpb/ompl_local/clearance_checker.hpp"
#include "mrpb/ompl_local/local_path.hpp"
#include "mrpb/planner.hpp"

namespace mrpb::ompl_local {

inline const std::vector<const char*> kGeometricPlanners = {"RRTConnect", "RRTstar", "BITstar",
                                                            "PRMstar"};
inline const std::vector<const char*> kStateSpaces = {"se2", "reeds_shepp", "dubins"};
inline const std::vector<const char*> kObjectives = {"length", "clearance"};

struct GeometricSolverDef {
  std::string planner = "RRTConnect";  // one of kGeometricPlanners
  std::string space = "se2";           // one of kStateSpaces
  double turning_radius = 0.3;         // m, Reeds-Shepp and Dubins
  std::string objective = "length";    // one of kObjectives
  double clearance_weight = 1.0;       // clearance objective: weight of the clearance term
  double preferred_clearance = 0.3;    // m of free space beyond the radius that costs nothing
  double range = 0.0;                  // m, tree extension step; 0 = OMPL's 0.2 * extent
  double goal_bias = 0.05;             // RRTstar
  double rewire_factor = 1.1;          // RRTstar, BITstar, PRMstar's k-nearest factor
  int samples_per_batch = 100;         // BITstar
  int iterations = 0;        // termination checks (about one per planner iteration); 0 = the
                             // planner's default budget, defaultIterations()
  double time_budget = 0.0;  // s of wall clock on top of the iterations; 0 = none
  // s of wall clock after which a solve ends whatever its budget: a guard against waits inside
  // OMPL, 25x what a default budget costs, so it never fires on a sane query.
  double wall_backstop = 0.5;
  bool simplify = true;         // shortcut and smooth the solution
  double goal_tolerance = 0.1;  // m from the local goal's position
  double check_step = 0.05;     // m between motion validity checks
  double path_spacing = 0.05;   // m between the poses of the returned path
};

// Budgets that keep one solve well under 20 ms on the MRPB local window (benchmarks/ompl_bench).
int defaultIterations(const std::string& planner);

struct GeometricQuery {
  mrpb_pose2 start{};
  mrpb_pose2 goal{};
  std::uint32_t seed = 1;  // OMPL's generator seed for this query
  // When set, receives the search tree's edges as point pairs (at most kMaxTreeEdges).
  std::vector<mrpb_point2>* tree = nullptr;
  // A goal walled off for the clearance (Reachability): search toward the nearest reached point
  // and return that path as approximate, or (false) return no path without searching.
  bool detour = true;
};

inline constexpr std::size_t kMaxTreeEdges = 4000;

struct GeometricSolution {
  std::vector<PathPoint> path;
  bool exact = false;   // reached the goal region (else the closest approach)
  long iterations = 0;  // termination checks used
  double cost = 0.0;    // objective cost of the returned path
};

// Bounds are the checker's map window. nullopt without a solution, or at once when the start
// or the goal is invalid (off the window or too close to an obstacle). Throws mrpb::Error on an
// unknown name.
std::optional<GeometricSolution> solveGeometric(const GeometricSolverDef& def,
                                                const GeometricQuery& query,
                                                const ClearanceChecker& checker, const Host& host);

// A solve that replaces the path a planner follows: the outcome, for the statistics, and the
// path when it is worth following, exact or approximate but ending more than goal_tolerance
// closer to the goal than the start.
struct Replanning {
  double solved = 0.0;                        // 0 no solution, 1 approximate, 2 exact
  double iterations = 0.0;                    // termination checks used
  std::optional<GeometricSolution> solution;  // nullopt: none, or no progress
};
Replanning replanGeometric(const GeometricSolverDef& def, const GeometricQuery& query,
                           const ClearanceChecker& checker, const Host& host);

// The schema entries of the solver settings the planners share, for a Params type deriving from
// GeometricSolverDef; `key` is a string literal (the schema keeps the pointer).
template <class P>
struct GeometricSolverEntries {
  using S = ParamSchema<P>;
  static typename S::Entry planner(const char* key = "planner") {
    return S::choice(key, &P::planner, kGeometricPlanners, "OMPL geometric planner.");
  }
  static typename S::Entry range(const char* key = "range") {
    return S::real(key, &P::range, 0.0, 10.0, "m",
                   "Tree extension step of RRTConnect and RRT*; 0 lets OMPL choose.");
  }
  static typename S::Entry iterations(const char* key = "iterations") {
    return S::integer(key, &P::iterations, 0, 10000000, "",
                      "Planning budget in termination checks (about one per planner iteration); "
                      "0 = the planner's default.");
  }
  static typename S::Entry timeBudget(const char* key = "time_budget") {
    return S::real(key, &P::time_budget, 0.0, 10.0, "s",
                   "Extra wall-clock limit per solve (breaks repeatability); 0 = none.");
  }
  static typename S::Entry wallBackstop(const char* key = "wall_backstop") {
    return S::real(key, &P::wall_backstop, 0.01, 60.0, "s",
                   "Wall-clock guard per solve; fires only on a pathological solve (which is then "
                   "not repeatable).");
  }
  static typename S::Entry simplify(const char* key = "simplify") {
    return S::flag(key, &P::simplify, "Shortcut and smooth the solution path.");
  }
  static typename S::Entry goalTolerance(const char* key = "goal_tolerance") {
    return S::real(key, &P::goal_tolerance, 0.01, 1.0, "m",
                   "Distance to the local goal that solves a query.");
  }
  static typename S::Entry checkStep(const char* key = "check_step") {
    return S::real(key, &P::check_step, 0.005, 0.5, "m", "Spacing of motion validity checks.");
  }
  static typename S::Entry pathSpacing(const char* key = "path_spacing") {
    return S::real(key, &P::path_spacing, 0.005, 0.5, "m", "Spacing of the poses of the path.");
  }
};

}  // namespace mrpb::ompl_local
