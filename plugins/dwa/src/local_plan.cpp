#include "mrpb/dwa/local_plan.hpp"

#include <algorithm>

namespace mrpb::dwa {

void cutPlanToWindow(std::span<const mrpb_pose2> plan, const mrpb_pose2& robot,
                     const mrpb::plugin::CostmapView& map, std::vector<mrpb_pose2>& out) {
  out.clear();
  const double half =
      std::max(map.width() * map.resolution() / 2.0, map.height() * map.resolution() / 2.0);
  const double sq_threshold = half * half;
  auto sqDist = [&](const mrpb_pose2& p) {
    const double dx = robot.x - p.x, dy = robot.y - p.y;
    return dx * dx + dy * dy;
  };
  std::size_t i = 0;
  while (i < plan.size() && sqDist(plan[i]) > sq_threshold) ++i;
  // The distance is tested before each pose is added, so the first pose outside is kept.
  double sq = 0.0;
  while (i < plan.size() && sq <= sq_threshold) {
    out.push_back(plan[i]);
    sq = sqDist(plan[i]);
    ++i;
  }
}

}  // namespace mrpb::dwa
