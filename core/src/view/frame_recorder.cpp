#include <utility>

#include "mrpb/episode_frames.hpp"

namespace mrpb {

FrameMap frameMapOf(const OccupancyGrid& grid) {
  FrameMap m{grid.info, std::vector<std::uint8_t>(grid.data.size())};
  for (std::size_t i = 0; i < grid.data.size(); ++i)
    m.cells[i] = grid.data[i] < 0 ? 2 : grid.data[i] >= 65 ? 1 : 0;
  return m;
}

FrameRecorder::FrameRecorder(const EpisodeDef& def, PlannerInstance& planner) : planner_(planner) {
  frames_.robot_radius = def.robot.radius;
  frames_.footprint_radius = def.footprint_radius > 0.0 ? def.footprint_radius : def.robot.radius;
  frames_.start = {def.start.x, def.start.y, def.start.theta};
  frames_.goal = {def.goal.x, def.goal.y, def.goal.theta};
  frames_.truth = frameMapOf(def.groundTruth());
  frames_.prior = frameMapOf(def.prior);
  frames_.geometry_offered = planner_.enableGeometry();
}

void FrameRecorder::add(const CallView& call) {
  const mrpb_observation& obs = call.observation;
  Frame& f = frames_.frames.emplace_back();
  f.t = obs.time;
  f.pose = obs.pose;
  const mrpb_scan_view& s = obs.scan;
  f.scan.origin = {s.sensor_pose.x, s.sensor_pose.y, s.sensor_pose.theta};
  f.scan.angle_min = s.angle_min;
  f.scan.angle_increment = s.angle_increment;
  f.scan.range_max = s.range_max;
  f.scan.ranges.assign(s.ranges, s.ranges + s.count);
  const mrpb_costmap_view& c = obs.local_costmap;
  f.costmap.info = {static_cast<int>(c.width), static_cast<int>(c.height), c.resolution, c.origin_x,
                    c.origin_y};
  f.costmap.data.assign(c.data, c.data + std::size_t{c.width} * c.height);
  for (std::uint32_t i = 0; i < obs.global_path.count; ++i)
    f.plan.push_back({obs.global_path.poses[i].x, obs.global_path.poses[i].y});
  for (const PedestrianState& p : call.pedestrians)
    f.pedestrians.push_back({p.position.x, p.position.y, p.velocity.x, p.velocity.y, p.radius});
  planner_.readGeometry(f.geometry);
  f.command_v = call.command.velocity.vx;
  f.command_omega = call.command.velocity.omega;
  f.status = call.status;
}

EpisodeFrames FrameRecorder::finish(const EpisodeResult& result, std::string planner,
                                    std::string scenario, std::string test) {
  frames_.planner = std::move(planner);
  frames_.scenario = std::move(scenario);
  frames_.test = std::move(test);
  frames_.outcome = std::string(outcomeName(result.outcome));
  frames_.detail = result.detail;
  frames_.log = result.log;
  frames_.collisions = result.collisions;
  return std::move(frames_);
}

}  // namespace mrpb
