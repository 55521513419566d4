#include "mrpb/ompl_local/control_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "mrpb/error.hpp"
#include "mrpb/ompl_local/reachability.hpp"
#include "ompl_runtime.hpp"

namespace mrpb::ompl_local {

namespace {

namespace ob = ompl::base;
namespace oc = ompl::control;

constexpr int kPose = 0;      // SE2 component of the compound state
constexpr int kVelocity = 1;  // (v, omega) component

class PositionProjection : public ob::ProjectionEvaluator {
 public:
  PositionProjection(const ob::StateSpace* space, double cell)
      : ob::ProjectionEvaluator(space), cell_(cell) {}
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override { cellSizes_ = {cell_, cell_}; }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> out) const override {
    const auto* p = se2Of(state, kPose);
    out[0] = p->getX();
    out[1] = p->getY();
  }

 private:
  double cell_;
};

UnicycleState unpack(const ob::State* state) {
  const auto* c = state->as<ob::CompoundState>();
  const auto* p = c->as<ob::SE2StateSpace::StateType>(kPose);
  const auto* v = c->as<ob::RealVectorStateSpace::StateType>(kVelocity);
  return {p->getX(), p->getY(), p->getYaw(), v->values[0], v->values[1]};
}

void pack(const UnicycleState& s, ob::State* state) {
  auto* c = state->as<ob::CompoundState>();
  c->as<ob::SE2StateSpace::StateType>(kPose)->setXY(s.x, s.y);
  // Any yaw comes in (MRPB's maze goal has 3.142 > pi); SE2's yaw range is [-pi, pi).
  c->as<ob::SE2StateSpace::StateType>(kPose)->setYaw(normalizeAngle(s.theta));
  c->as<ob::RealVectorStateSpace::StateType>(kVelocity)->values[0] = s.v;
  c->as<ob::RealVectorStateSpace::StateType>(kVelocity)->values[1] = s.omega;
}

// The (v, omega) range of the limits: the velocity part of a state and a control alike.
ob::RealVectorBounds velocityBounds(const VelocityLimits& limits) {
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, limits.min_v);
  bounds.setHigh(0, limits.max_v);
  bounds.setLow(1, -limits.max_omega);
  bounds.setHigh(1, limits.max_omega);
  return bounds;
}

ob::StateSpacePtr makeSpace(const ControlSolverDef& def, const VelocityLimits& limits,
                            const DistanceField& field) {
  auto pose = std::make_shared<ob::SE2StateSpace>();
  pose->setBounds(windowBounds(field));
  auto velocity = std::make_shared<ob::RealVectorStateSpace>(2);
  velocity->setBounds(velocityBounds(limits));
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(pose, 1.0);
  space->addSubspace(velocity, def.velocity_weight);
  space->registerDefaultProjection(
      std::make_shared<PositionProjection>(space.get(), def.projection_cell));
  return space;
}

oc::ControlSpacePtr makeControls(const ob::StateSpacePtr& space, const VelocityLimits& limits) {
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  controls->setBounds(velocityBounds(limits));
  return controls;
}

// OMPL 1.5's SST gives every witness its own state and control but frees neither
// (SST::freeMemory only deletes the witness): 7.5 MB per short ompl_control episode, found by
// LeakSanitizer. They are freed here, before SST's own clean-up, and nulled so that an OMPL
// which frees them itself (null-checked, as it does for tree motions) does not free them twice.
class WitnessFreeingSst : public oc::SST {
 public:
  using oc::SST::SST;
  WitnessFreeingSst(const WitnessFreeingSst&) = delete;
  WitnessFreeingSst& operator=(const WitnessFreeingSst&) = delete;
  ~WitnessFreeingSst() override { freeWitnessMemory(); }
  void clear() override {
    freeWitnessMemory();
    oc::SST::clear();
  }

 private:
  void freeWitnessMemory() {
    if (!witnesses_) return;
    std::vector<Motion*> witnesses;
    witnesses_->list(witnesses);
    for (Motion* w : witnesses) {
      if (w->state_ != nullptr) si_->freeState(w->state_);
      if (w->control_ != nullptr) siC_->freeControl(w->control_);
      w->state_ = nullptr;
      w->control_ = nullptr;
    }
  }
};

ob::PlannerPtr makePlanner(const ControlSolverDef& def, const oc::SpaceInformationPtr& si) {
  if (def.planner == "SST") {
    auto p = std::make_shared<WitnessFreeingSst>(si);
    p->setGoalBias(def.goal_bias);
    p->setSelectionRadius(def.selection_radius);
    p->setPruningRadius(def.pruning_radius);
    return p;
  }
  if (def.planner == "KPIECE1") {
    auto p = std::make_shared<oc::KPIECE1>(si);
    p->setGoalBias(def.goal_bias);
    p->setBorderFraction(def.border_fraction);
    return p;
  }
  throw Error("ompl_control: parameter 'planner': unknown planner '" + def.planner + "'");
}

ControlSolution toSolution(oc::PathControl& path, const ob::ProblemDefinition& pdef) {
  ControlSolution out;
  for (std::size_t i = 0; i < path.getControlCount(); ++i) {
    const auto* u = path.getControl(i)->as<oc::RealVectorControlSpace::ControlType>();
    out.controls.push_back({u->values[0], u->values[1], path.getControlDuration(i)});
  }
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    out.states.push_back(unpack(path.getState(i)));
  out.exact = pdef.hasExactSolution();
  const UnicycleState& last = out.states.back();
  const auto* goal = pdef.getGoal()->as<ob::GoalState>()->getState();
  const auto* g = se2Of(goal, kPose);
  out.goal_distance = std::hypot(last.x - g->getX(), last.y - g->getY());
  return out;
}

}  // namespace

int defaultControlIterations(const std::string& planner) { return planner == "SST" ? 150 : 4000; }

std::optional<ControlSolution> solveControl(const ControlSolverDef& def, const ControlQuery& query,
                                            const VelocityLimits& limits,
                                            const ClearanceChecker& checker, const Host& host) {
  OmplSolveLock lock(host, query.seed);
  auto space = makeSpace(def, limits, checker.field());
  auto si = std::make_shared<oc::SpaceInformation>(space, makeControls(space, limits));
  const int substeps = def.integration_substeps;
  si->setStatePropagator([limits, substeps](const ob::State* from, const oc::Control* control,
                                            double duration, ob::State* to) {
    const auto* u = control->as<oc::RealVectorControlSpace::ControlType>();
    pack(propagate(unpack(from), u->values[0], u->values[1], duration, substeps, limits), to);
  });
  si->setStateValidityChecker(std::make_shared<ClearanceValidity>(si, checker, kPose));
  si->setPropagationStepSize(query.control_period / def.steps_per_period);
  si->setMinMaxControlDuration(
      static_cast<unsigned>(def.steps_per_period),
      static_cast<unsigned>(def.steps_per_period * def.max_control_periods));
  si->setup();

  ob::ScopedState<> start(space), goal(space);
  pack(query.start, start.get());
  pack({query.goal.x, query.goal.y, query.goal.theta, 0.0, 0.0}, goal.get());
  if (!validEndpoints(*si, start.get(), goal.get())) return std::nullopt;
  // Propagation checks each step; a step covers at most max_v x its duration.
  const std::optional<Point2> detour = detourFor(
      checker, {query.start.x, query.start.y}, {query.goal.x, query.goal.y}, def.goal_tolerance,
      std::max(limits.max_v, -limits.min_v) * si->getPropagationStepSize());
  if (detour) pack({detour->x, detour->y, query.goal.theta, 0.0, 0.0}, goal.get());
  // SST publishes its solution only after its loop and leaves the loop early only once a
  // solution satisfies the objective's cost threshold: an infinite threshold makes the first
  // exact solution final (KPIECE1 stops there anyway).
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  if (def.stop_at_first_solution) {
    objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  }
  auto pdef = positionQuery(si, start.get(), goal.get(), kPose, def.goal_tolerance, objective);

  auto planner = makePlanner(def, si);
  const std::optional<long> used =
      solveWithin(*planner, pdef, limitsOf(def, defaultControlIterations(def.planner)), host);
  if (query.tree != nullptr) appendTreeEdges(*planner, kPose, kMaxControlTreeEdges, *query.tree);
  if (!used) return std::nullopt;
  auto* path = pdef->getSolutionPath()->as<oc::PathControl>();
  if (path == nullptr || path->getControlCount() == 0) return std::nullopt;
  ControlSolution out = toSolution(*path, *pdef);
  out.iterations = *used;
  if (detour) {  // judged against the goal asked for, not the one searched for
    out.exact = false;
    out.goal_distance =
        std::hypot(out.states.back().x - query.goal.x, out.states.back().y - query.goal.y);
  }
  return out;
}

}  // namespace mrpb::ompl_local
