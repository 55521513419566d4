#include "mrpb/ompl_local/reachability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrpb::ompl_local {

namespace {

// A centre whose interpolated clearance misses the requirement by rounding alone still counts:
// the flood may only err toward reaching more.
constexpr double kSlackTolerance = 1e-9;

}  // namespace

Reachability::Reachability(const ClearanceChecker& checker, Point2 start, Point2 goal,
                           double tolerance)
    : checker_(&checker), goal_(goal), tolerance_(tolerance) {
  // Where the flood cannot run it claims nothing: the goal may be reached.
  goal_reached_ = true;
  const DistanceField& field = checker.field();
  if (field.width() < 2 || field.height() < 2 || !field.containsPoint(start.x, start.y)) return;
  cells_x_ = field.width();
  squares_x_ = field.width() - 1;
  squares_y_ = field.height() - 1;
  centre_valid_.assign(static_cast<std::size_t>(field.width()) * field.height(), -1);
  reached_.assign(static_cast<std::size_t>(squares_x_) * squares_y_, false);
  const int first = squareAt(start.x, start.y);
  if (!open(first)) return;
  goal_reached_ = false;
  std::vector<int> queue{first};
  reached_[first] = true;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int s = queue[head];
    if (goalDistance(s) <= tolerance_) {
      goal_reached_ = true;
      return;
    }
    const int sx = s % squares_x_, sy = s / squares_x_;
    for (int ny = std::max(0, sy - 1); ny <= std::min(squares_y_ - 1, sy + 1); ++ny) {
      for (int nx = std::max(0, sx - 1); nx <= std::min(squares_x_ - 1, sx + 1); ++nx) {
        const int n = ny * squares_x_ + nx;
        if (reached_[n] || !open(n)) continue;
        reached_[n] = true;
        queue.push_back(n);
      }
    }
  }
}

std::optional<Point2> Reachability::nearestReached() const {
  if (goal_reached_) return std::nullopt;
  std::optional<Point2> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int s = 0; s < static_cast<int>(reached_.size()); ++s) {
    if (!reached_[s]) continue;
    const int sx = s % squares_x_, sy = s / squares_x_;
    for (int cy = sy; cy <= sy + 1; ++cy) {
      for (int cx = sx; cx <= sx + 1; ++cx) {
        if (centre_valid_[static_cast<std::size_t>(cy) * cells_x_ + cx] != 1) continue;
        const Point2 p{centreX(cx), centreY(cy)};
        const double d = std::hypot(p.x - goal_.x, p.y - goal_.y);
        if (d < best_distance) {
          best_distance = d;
          best = p;
        }
      }
    }
  }
  return best;
}

// The square DistanceField::clearance interpolates a point in.
int Reachability::squareAt(double wx, double wy) const {
  const DistanceField& f = checker_->field();
  const double gx = std::clamp((wx - f.originX()) / f.resolution() - 0.5, 0.0, f.width() - 1.0);
  const double gy = std::clamp((wy - f.originY()) / f.resolution() - 0.5, 0.0, f.height() - 1.0);
  const int sx = std::min(static_cast<int>(gx), squares_x_ - 1);
  const int sy = std::min(static_cast<int>(gy), squares_y_ - 1);
  return sy * squares_x_ + sx;
}

// Every corner is evaluated (not only until one is valid), so that nearestReached sees each
// reached square's valid corners.
bool Reachability::open(int square) {
  const int sx = square % squares_x_, sy = square / squares_x_;
  bool any = false;
  for (int cy = sy; cy <= sy + 1; ++cy)
    for (int cx = sx; cx <= sx + 1; ++cx) any = centreValid(cx, cy) || any;
  return any;
}

bool Reachability::centreValid(int cx, int cy) {
  std::int8_t& v = centre_valid_[static_cast<std::size_t>(cy) * cells_x_ + cx];
  if (v < 0) v = checker_->slack(centreX(cx), centreY(cy)) >= -kSlackTolerance ? 1 : 0;
  return v == 1;
}

double Reachability::centreX(int cx) const {
  const DistanceField& f = checker_->field();
  return f.originX() + (cx + 0.5) * f.resolution();
}

double Reachability::centreY(int cy) const {
  const DistanceField& f = checker_->field();
  return f.originY() + (cy + 0.5) * f.resolution();
}

double Reachability::goalDistance(int square) const {
  const int sx = square % squares_x_, sy = square / squares_x_;
  const double half = 0.5 * checker_->field().resolution();
  const double dx = std::max({centreX(sx) - half - goal_.x, 0.0, goal_.x - centreX(sx + 1) - half});
  const double dy = std::max({centreY(sy) - half - goal_.y, 0.0, goal_.y - centreY(sy + 1) - half});
  return std::hypot(dx, dy);
}

std::optional<Point2> detourFor(const ClearanceChecker& checker, Point2 start, Point2 goal,
                                double tolerance, double spacing) {
  if (!Reachability::covers(checker.field(), spacing)) return std::nullopt;
  const Reachability reach(checker, start, goal, tolerance);
  if (reach.goalMayBeReached()) return std::nullopt;
  return reach.nearestReached().value_or(start);
}

}  // namespace mrpb::ompl_local
