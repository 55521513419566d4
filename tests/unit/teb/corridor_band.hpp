// A band on the corridor scene as the planner's first call makes it (the plan window from the
// robot at the start, initialised and resized), with that call's costmap obstacles.
#pragma once

#include <vector>

#include "mrpb/teb/band.hpp"
#include "mrpb/teb/corridor_scene.hpp"
#include "mrpb/teb/obstacles.hpp"
#include "mrpb/teb/plan_window.hpp"
#include "mrpb/teb/problem.hpp"

namespace mrpb::teb {

struct CorridorBand {
  testing::CorridorScene scene;
  TebConfig cfg;
  Band band;
  std::vector<Vec2> obstacles;
  Pose2 robot{0.0, 0.0, 0.0};

  CorridorBand() {
    std::vector<Pose2> plan;
    for (const mrpb_pose2& p : scene.path()) plan.push_back({p.x, p.y, p.theta});
    const PlanWindow w = planWindow(plan, robot, {3.0, 2.75, true});
    band = initBandFromPlan(w.poses, {cfg.max_vel_x, cfg.max_vel_theta, true, false, 3, 1e-3});
    autoResize(band, cfg.dt_ref, cfg.dt_hysteresis, cfg.min_samples, cfg.max_samples, false);
    obstacles = costmapObstacles(scene.observation().local_costmap, robot, 1.5);
  }
  ProblemInputs inputs() const { return {obstacles, {}, {}, {0.3, 0.1}}; }
  double objective(const Band& b) const {
    const Problem p(cfg, b, inputs(), 1.0);
    const std::vector<double> z = p.variables(b);
    return p.evaluate(z.data(), nullptr, nullptr);
  }
};

}  // namespace mrpb::teb
