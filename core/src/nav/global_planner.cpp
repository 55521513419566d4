#include "mrpb/global_planner.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "global_planner_path.hpp"
#include "global_planner_wavefront.hpp"
#include "mrpb/error.hpp"

namespace mrpb {
namespace {

// Interior poses closer than this (cells) to the previous one are dropped, so that every
// bearing is taken over a real step.
constexpr double kMinPoseSeparation = 0.25;

void validate(const GlobalPlannerDef& def) {
  const auto bad = [](const char* field, const std::string& expected, const std::string& got) {
    throw Error("GlobalPlannerDef." + std::string(field) + ": expected " + expected + ", got " +
                got);
  };
  if (def.lethal_cost < 2 || def.lethal_cost > 255) {
    bad("lethal_cost", "2..255", std::to_string(def.lethal_cost));
  }
  if (def.neutral_cost < 1 || def.neutral_cost >= def.lethal_cost) {
    bad("neutral_cost", "1..lethal_cost - 1", std::to_string(def.neutral_cost));
  }
  if (!std::isfinite(def.cost_factor) || def.cost_factor < 0.0) {
    bad("cost_factor", "a finite value >= 0", std::to_string(def.cost_factor));
  }
  if (!std::isfinite(def.default_tolerance) || def.default_tolerance < 0.0) {
    bad("default_tolerance", "a finite distance >= 0 m", std::to_string(def.default_tolerance));
  }
}

void checkCostmap(const CostGrid& costmap) {
  const GridInfo& info = costmap.info;
  if (info.width < 3 || info.height < 3) {
    throw Error("global planner costmap: expected at least 3 x 3 cells, got " +
                std::to_string(info.width) + " x " + std::to_string(info.height));
  }
  if (info.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw Error("global planner costmap: expected fewer than 2^32 cells, got " +
                std::to_string(info.size()));
  }
  if (costmap.data.size() != info.size()) {
    throw Error("global planner costmap: expected " + std::to_string(info.size()) +
                " cells (width x height), got " + std::to_string(costmap.data.size()));
  }
  if (!(info.resolution > 0.0) || !std::isfinite(info.resolution)) {
    throw Error("global planner costmap: expected a resolution > 0 m, got " +
                std::to_string(info.resolution));
  }
}

// Offset map coordinates (cell centres at integers) of a world point.
Vec2 toOffsetMap(const GridInfo& info, const Pose2& p) {
  return {(p.x - info.origin_x) / info.resolution - 0.5,
          (p.y - info.origin_y) / info.resolution - 0.5};
}

Pose2 toWorld(const GridInfo& info, Vec2 m) {
  return {info.origin_x + (m.x + 0.5) * info.resolution,
          info.origin_y + (m.y + 0.5) * info.resolution, 0.0};
}

// The cell of a world point if it is one of the map's inner cells (the outer ring is lethal).
std::optional<nav::Cell> innerCell(const GridInfo& info, const Pose2& p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return std::nullopt;
  const double fx = std::floor((p.x - info.origin_x) / info.resolution);
  const double fy = std::floor((p.y - info.origin_y) / info.resolution);
  if (fx < 1.0 || fy < 1.0 || fx > info.width - 2.0 || fy > info.height - 2.0) return std::nullopt;
  return nav::Cell{static_cast<int>(fx), static_cast<int>(fy)};
}

void orient(PlanOrientation mode, double goal_yaw, std::vector<Pose2>& plan) {
  plan.back().theta = goal_yaw;
  for (std::size_t i = plan.size() - 1; i-- > 0;) {
    const double ex = plan[i + 1].x - plan[i].x, ey = plan[i + 1].y - plan[i].y;
    if (mode == PlanOrientation::kNone) {
      plan[i].theta = 0.0;
    } else {
      plan[i].theta = (ex == 0.0 && ey == 0.0) ? plan[i + 1].theta : std::atan2(ey, ex);
    }
  }
}

}  // namespace

class GlobalPlanner::Impl {
 public:
  explicit Impl(const GlobalPlannerDef& def) : def_(def) { validate(def_); }

  bool makePlan(const CostGrid& costmap, const Pose2& start, const Pose2& goal,
                std::vector<Pose2>& plan);
  const std::vector<float>& potential() const { return potential_; }
  const std::string& lastFailure() const { return failure_; }

 private:
  bool fail(std::string why, std::vector<Pose2>& plan) {
    failure_ = std::move(why);
    plan.clear();
    return false;
  }
  std::optional<Pose2> nearestReachable(const GridInfo& info, const Pose2& goal) const;
  void assemble(const GridInfo& info, const Pose2& start, const Pose2& target,
                std::vector<Pose2>& plan) const;

  GlobalPlannerDef def_;
  nav::CellCosts costs_;
  nav::Wavefront wavefront_;
  nav::PathTracer tracer_;
  std::vector<float> potential_;
  std::vector<Vec2> points_;
  std::string failure_;
};

bool GlobalPlanner::Impl::makePlan(const CostGrid& costmap, const Pose2& start, const Pose2& goal,
                                   std::vector<Pose2>& plan) {
  checkCostmap(costmap);
  const GridInfo& info = costmap.info;
  potential_.clear();
  const auto start_cell = innerCell(info, start);
  if (!start_cell) return fail("the start is not on the map's inner cells", plan);
  const auto goal_cell = innerCell(info, goal);
  if (!goal_cell) return fail("the goal is not on the map's inner cells", plan);

  nav::buildCellCosts(costmap, def_, start_cell->x, start_cell->y, costs_);
  const Vec2 s = toOffsetMap(info, start);
  const bool reached =
      wavefront_.propagate(costs_, def_, s.x, s.y, goal_cell->x, goal_cell->y, potential_);
  Pose2 target = goal;
  if (!reached) {
    const auto near = nearestReachable(info, goal);
    if (!near) return fail("the goal cannot be reached from the start", plan);
    target = *near;
  }
  const auto target_cell = innerCell(info, target);
  nav::clearEndpoint(costmap, costs_, def_.use_quadratic, target_cell->x, target_cell->y, 2,
                     potential_);

  const Vec2 t = toOffsetMap(info, target);
  std::string why;
  const bool traced = def_.use_grid_path
                          ? tracer_.gridPath(costs_, potential_, s, t, points_, why)
                          : tracer_.gradientPath(costs_, potential_, s, t, points_, why);
  if (!traced) return fail("path extraction failed: " + why, plan);
  assemble(info, start, target, plan);
  failure_.clear();
  return true;
}

// navfn's tolerance search: the point of the (2 tol)^2 square around the goal, sampled at the
// resolution, nearest to the goal whose cell the wavefront reached.
std::optional<Pose2> GlobalPlanner::Impl::nearestReachable(const GridInfo& info,
                                                           const Pose2& goal) const {
  const int k = static_cast<int>(std::floor(def_.default_tolerance / info.resolution + 1e-9));
  std::optional<Pose2> best;
  double best_d2 = 0.0;
  for (int j = -k; j <= k; ++j) {
    for (int i = -k; i <= k; ++i) {
      const Pose2 p{goal.x + i * info.resolution, goal.y + j * info.resolution, goal.theta};
      const auto cell = innerCell(info, p);
      if (!cell) continue;
      const std::size_t n = costs_.index(cell->x, cell->y);
      if (!(potential_[n] < kPotentialUnreached) || !costs_.passable(n)) continue;
      const double d2 = static_cast<double>(i * i + j * j);
      if (!best || d2 < best_d2) {
        best = p;
        best_d2 = d2;
      }
    }
  }
  return best;
}

// The traced points (goal to start) as poses from the start to `target`.
void GlobalPlanner::Impl::assemble(const GridInfo& info, const Pose2& start, const Pose2& target,
                                   std::vector<Pose2>& plan) const {
  const double min_sep = kMinPoseSeparation * info.resolution;
  plan.assign(1, Pose2{start.x, start.y, 0.0});
  for (std::size_t i = points_.size() - 1; i-- > 1;) {
    const Pose2 p = toWorld(info, points_[i]);
    if (distance(p, plan.back()) >= min_sep) plan.push_back(p);
  }
  if (plan.size() > 1 && distance(plan.back(), target) < min_sep) plan.pop_back();
  plan.push_back(target);
  orient(def_.orientation, target.theta, plan);
}

GlobalPlanner::GlobalPlanner(const GlobalPlannerDef& def) : impl_(std::make_unique<Impl>(def)) {}
GlobalPlanner::~GlobalPlanner() = default;
GlobalPlanner::GlobalPlanner(GlobalPlanner&&) noexcept = default;
GlobalPlanner& GlobalPlanner::operator=(GlobalPlanner&&) noexcept = default;

bool GlobalPlanner::makePlan(const CostGrid& costmap, const Pose2& start, const Pose2& goal,
                             std::vector<Pose2>& plan) {
  return impl_->makePlan(costmap, start, goal, plan);
}
const std::vector<float>& GlobalPlanner::potential() const { return impl_->potential(); }
const std::string& GlobalPlanner::lastFailure() const { return impl_->lastFailure(); }

std::vector<Pose2> prunePlan(const std::vector<Pose2>& plan, const Pose2& robot,
                             double search_length) {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  double along = 0.0;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (i > 0) along += distance(plan[i - 1], plan[i]);
    if (along > search_length) break;
    const double d = distance(plan[i], robot);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return {plan.begin() + static_cast<std::ptrdiff_t>(best), plan.end()};
}

}  // namespace mrpb
