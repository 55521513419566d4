#include "mrpb/ompl_local/local_path.hpp"

#include <cmath>
#include <limits>

namespace mrpb::ompl_local {

namespace {

bool insideWindow(const DistanceField& f, double x, double y, double margin) {
  return x >= f.originX() + margin && y >= f.originY() + margin &&
         x <= f.originX() + f.width() * f.resolution() - margin &&
         y <= f.originY() + f.height() * f.resolution() - margin;
}

// The index of the raw lookahead pose (before validity), and whether it ends the path.
std::size_t lookaheadIndex(std::span<const mrpb_pose2> path, const DistanceField& field,
                           const LocalGoalDef& def) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (!insideWindow(field, path[i].x, path[i].y, def.window_margin)) return i - 1;
    length += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
    if (length >= def.lookahead) return i;
  }
  return path.size() - 1;
}

// Local paths and global plans alike: any points with x and y.
template <class Point>
std::size_t nearestOf(std::span<const Point> path, double x, double y) {
  std::size_t best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double d2 = (path[i].x - x) * (path[i].x - x) + (path[i].y - y) * (path[i].y - y);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}

}  // namespace

std::optional<LocalGoal> selectLocalGoal(std::span<const mrpb_pose2> path,
                                         const ClearanceChecker& checker, const LocalGoalDef& def) {
  if (path.empty()) return std::nullopt;
  const std::size_t chosen = lookaheadIndex(path, checker.field(), def);
  auto goalAt = [&](std::size_t i) { return LocalGoal{path[i], i + 1 == path.size()}; };
  for (std::size_t i = chosen + 1; i-- > 0;) {
    if (checker.isValid(path[i].x, path[i].y)) return goalAt(i);
  }
  for (std::size_t i = chosen + 1; i < path.size(); ++i) {
    if (!insideWindow(checker.field(), path[i].x, path[i].y, def.window_margin)) break;
    if (checker.isValid(path[i].x, path[i].y)) return goalAt(i);
  }
  return std::nullopt;
}

std::size_t nearestIndex(std::span<const PathPoint> path, double x, double y) {
  return nearestOf(path, x, y);
}

std::size_t nearestIndex(std::span<const mrpb_pose2> path, double x, double y) {
  return nearestOf(path, x, y);
}

bool isPathValidAhead(std::span<const PathPoint> path, double x, double y,
                      const ClearanceChecker& checker, double step) {
  if (path.empty()) return false;
  const std::size_t start = nearestIndex(path, x, y);
  for (std::size_t i = start; i + 1 < path.size(); ++i) {
    if (!checker.isSegmentValid(path[i].x, path[i].y, path[i + 1].x, path[i + 1].y, step)) {
      return false;
    }
  }
  return checker.isValid(path.back().x, path.back().y);
}

}  // namespace mrpb::ompl_local
