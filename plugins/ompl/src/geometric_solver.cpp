#include "mrpb/ompl_local/geometric_solver.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/objectives/StateCostIntegralObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "mrpb/error.hpp"
#include "mrpb/ompl_local/reachability.hpp"
#include "mrpb/ompl_local/unicycle.hpp"
#include "ompl_runtime.hpp"

namespace mrpb::ompl_local {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// Path length plus weight x the integral of the clearance shortfall below the preferred
// clearance: cost density 1 + w * max(0, 1 - slack / preferred) per metre. The density is at
// least 1, so the space distance stays an admissible heuristic for informed planners.
class ClearanceObjective : public ob::StateCostIntegralObjective {
 public:
  ClearanceObjective(const ob::SpaceInformationPtr& si, const ClearanceChecker& checker,
                     double weight, double preferred)
      : ob::StateCostIntegralObjective(si, true),
        checker_(checker),
        weight_(weight),
        preferred_(preferred) {}

  ob::Cost stateCost(const ob::State* s) const override {
    const auto* p = s->as<ob::SE2StateSpace::StateType>();
    const double slack = checker_.slack(p->getX(), p->getY());
    return ob::Cost(1.0 + weight_ * std::max(0.0, 1.0 - slack / preferred_));
  }
  ob::Cost motionCostHeuristic(const ob::State* a, const ob::State* b) const override {
    return ob::Cost(si_->distance(a, b));
  }

 private:
  const ClearanceChecker& checker_;
  double weight_;
  double preferred_;
};

// PRM* whose solve runs in the calling thread: OMPL's own PRM::solve checks for solutions in a
// second thread on a wall-clock schedule and alternates growth and expansion by time, which
// makes its result depend on timing. Here the roadmap grows until the budget ends, then the
// best start-goal path is extracted once.
class SerialPRMstar : public og::PRMstar {
 public:
  using og::PRMstar::PRMstar;

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    checkValidity();
    while (const ob::State* st = pis_.nextStart())
      startM_.push_back(addMilestone(si_->cloneState(st)));
    if (const ob::State* st = pis_.nextGoal(ptc))
      goalM_.push_back(addMilestone(si_->cloneState(st)));
    if (startM_.empty() || goalM_.empty()) return ob::PlannerStatus::INVALID_START;
    growRoadmap(ptc);
    ob::PathPtr solution;
    maybeConstructSolution(startM_, goalM_, solution);  // false unless the cost threshold is met
    if (!solution) return ob::PlannerStatus::TIMEOUT;
    pdef_->addSolutionPath(solution, false, -1.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
  }
};

ob::StateSpacePtr makeSpace(const GeometricSolverDef& def, const DistanceField& field) {
  std::shared_ptr<ob::SE2StateSpace> space;
  if (def.space == "se2") {
    space = std::make_shared<ob::SE2StateSpace>();
  } else if (def.space == "reeds_shepp") {
    space = std::make_shared<ob::ReedsSheppStateSpace>(def.turning_radius);
  } else if (def.space == "dubins") {
    space = std::make_shared<ob::DubinsStateSpace>(def.turning_radius);
  } else {
    throw Error("ompl_geometric: parameter 'space': unknown space '" + def.space + "'");
  }
  space->setBounds(windowBounds(field));
  return space;
}

ob::PlannerPtr makePlanner(const GeometricSolverDef& def, const ob::SpaceInformationPtr& si) {
  if (def.planner == "RRTConnect") {
    auto p = std::make_shared<og::RRTConnect>(si);
    if (def.range > 0.0) p->setRange(def.range);
    return p;
  }
  if (def.planner == "RRTstar") {
    auto p = std::make_shared<og::RRTstar>(si);
    if (def.range > 0.0) p->setRange(def.range);
    p->setGoalBias(def.goal_bias);
    p->setRewireFactor(def.rewire_factor);
    return p;
  }
  if (def.planner == "BITstar") {
    auto p = std::make_shared<og::BITstar>(si);
    p->setSamplesPerBatch(static_cast<unsigned>(def.samples_per_batch));
    p->setRewireFactor(def.rewire_factor);
    return p;
  }
  if (def.planner == "PRMstar") {
    // The roadmap is undirected: it cannot represent a space whose paths are one-way.
    if (def.space == "dubins") throw Error("ompl_geometric: PRMstar cannot plan in 'dubins' space");
    return std::make_shared<SerialPRMstar>(si);
  }
  throw Error("ompl_geometric: parameter 'planner': unknown planner '" + def.planner + "'");
}

ob::OptimizationObjectivePtr makeObjective(const GeometricSolverDef& def,
                                           const ob::SpaceInformationPtr& si,
                                           const ClearanceChecker& checker) {
  if (def.objective == "length") return std::make_shared<ob::PathLengthOptimizationObjective>(si);
  if (def.objective == "clearance") {
    return std::make_shared<ClearanceObjective>(si, checker, def.clearance_weight,
                                                def.preferred_clearance);
  }
  throw Error("ompl_geometric: parameter 'objective': unknown objective '" + def.objective + "'");
}

// Dense poses at about `spacing`; Reeds-Shepp paths mark where the robot drives backwards
// (motion against the heading). SE2 headings are arbitrary samples, so those poses take the
// bearing of their segment instead.
std::vector<PathPoint> toPathPoints(og::PathGeometric& path, const GeometricSolverDef& def) {
  path.interpolate(std::max<unsigned>(
      2, static_cast<unsigned>(std::ceil(path.length() / std::max(def.path_spacing, 1e-3)))));
  std::vector<PathPoint> out;
  out.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const auto* s = path.getState(i)->as<ob::SE2StateSpace::StateType>();
    out.push_back({s->getX(), s->getY(), s->getYaw(), false});
  }
  for (std::size_t i = 0; i + 1 < out.size(); ++i) {
    const double dx = out[i + 1].x - out[i].x, dy = out[i + 1].y - out[i].y;
    if (def.space == "se2") {
      if (std::hypot(dx, dy) > 1e-9) out[i].theta = std::atan2(dy, dx);
    } else if (def.space == "reeds_shepp") {
      out[i].reverse = dx * std::cos(out[i].theta) + dy * std::sin(out[i].theta) < 0.0;
    }
  }
  if (out.size() >= 2) out.back().reverse = out[out.size() - 2].reverse;
  return out;
}

}  // namespace

int defaultIterations(const std::string& planner) {
  if (planner == "RRTstar") return 200;
  if (planner == "BITstar") return 800;
  if (planner == "PRMstar") return 500;
  return 5000;  // RRTConnect stops at its first solution; this only bounds a failing search
}

std::optional<GeometricSolution> solveGeometric(const GeometricSolverDef& def,
                                                const GeometricQuery& query,
                                                const ClearanceChecker& checker, const Host& host) {
  OmplSolveLock lock(host, query.seed);
  const DistanceField& field = checker.field();
  auto space = makeSpace(def, field);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ClearanceValidity>(si, checker, -1));
  si->setStateValidityCheckingResolution(
      std::clamp(def.check_step / space->getMaximumExtent(), 1e-5, 1.0));
  si->setup();

  ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
  start->setXY(query.start.x, query.start.y);
  // Poses may carry any yaw (MRPB's maze goal has 3.142 > pi); SE2's yaw range is [-pi, pi).
  start->setYaw(normalizeAngle(query.start.theta));
  goal->setXY(query.goal.x, query.goal.y);
  goal->setYaw(normalizeAngle(query.goal.theta));
  if (!validEndpoints(*si, start.get(), goal.get())) return std::nullopt;
  const std::optional<Point2> detour =
      detourFor(checker, {query.start.x, query.start.y}, {query.goal.x, query.goal.y},
                def.goal_tolerance, def.check_step);
  if (detour && !query.detour) return std::nullopt;
  if (detour) goal->setXY(detour->x, detour->y);
  auto objective = makeObjective(def, si, checker);
  auto pdef = positionQuery(si, start.get(), goal.get(), -1, def.goal_tolerance, objective);

  auto planner = makePlanner(def, si);
  const std::optional<long> used =
      solveWithin(*planner, pdef, limitsOf(def, defaultIterations(def.planner)), host);
  if (query.tree != nullptr) appendTreeEdges(*planner, -1, kMaxTreeEdges, *query.tree);
  if (!used) return std::nullopt;
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  if (path == nullptr || path->getStateCount() < 2) return std::nullopt;
  og::PathGeometric solved(*path);
  if (def.simplify) og::PathSimplifier(si, pdef->getGoal(), objective).simplifyMax(solved);

  GeometricSolution out;
  out.exact = pdef->hasExactSolution() && !detour;
  out.iterations = *used;
  out.cost = solved.cost(objective).value();
  out.path = toPathPoints(solved, def);
  return out;
}

Replanning replanGeometric(const GeometricSolverDef& def, const GeometricQuery& query,
                           const ClearanceChecker& checker, const Host& host) {
  Replanning out;
  out.solution = solveGeometric(def, query, checker, host);
  if (!out.solution) return out;
  out.solved = out.solution->exact ? 2.0 : 1.0;
  out.iterations = static_cast<double>(out.solution->iterations);
  const PathPoint& end = out.solution->path.back();
  const double start_gap = std::hypot(query.start.x - query.goal.x, query.start.y - query.goal.y);
  const double end_gap = std::hypot(end.x - query.goal.x, end.y - query.goal.y);
  if (!out.solution->exact && end_gap >= start_gap - def.goal_tolerance) out.solution.reset();
  return out;
}

}  // namespace mrpb::ompl_local
