// Whether a local goal can be reached at all, decided on the clearance field's samples before
// an OMPL search spends its whole budget finding out. A search whose goal is walled off runs to
// its last iteration on every call and returns the tree node nearest the goal; on the BARN
// worlds such calls were most of the OMPL planners' time (docs/planners/ompl.md). Here that case
// is known from a flood fill, and the search is pointed at the nearest point the flood reached.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "mrpb/ompl_local/clearance_checker.hpp"

namespace mrpb::ompl_local {

struct Point2 {
  double x = 0.0, y = 0.0;
};

// The flood runs over the squares between four neighbouring cell centres, a square being open
// when one of its corners is valid. The clearance is interpolated between centres, so every
// valid point lies in an open square; two points at most one cell apart lie in the same or in
// 8-adjacent squares. A path whose states and motion checks are at most one cell apart therefore
// never leaves the squares flooded from its start.
class Reachability {
 public:
  // Floods from (sx, sy) until a square within `tolerance` of (gx, gy) is reached, or all are.
  Reachability(const ClearanceChecker& checker, Point2 start, Point2 goal, double tolerance);

  // False only when no path checked at most one cell apart joins the start to a point within
  // the tolerance of the goal; true as well when the flood could not run (a field under 2 x 2
  // cells, or an invalid start).
  bool goalMayBeReached() const { return goal_reached_; }
  // When the goal is not reached: the valid cell centre of a reached square nearest the goal;
  // nullopt when there is none (or when the goal was reached).
  std::optional<Point2> nearestReached() const;

  // Whether the guarantee holds for checks `spacing` m apart.
  static bool covers(const DistanceField& field, double spacing) {
    return spacing <= field.resolution();
  }

 private:
  int squareAt(double wx, double wy) const;
  bool open(int square);
  bool centreValid(int cx, int cy);
  double centreX(int cx) const;
  double centreY(int cy) const;
  // Distance from the goal to the area a square stands for (its span between centres, grown by
  // half a cell for the strips between the outer centres and the window's edge).
  double goalDistance(int square) const;

  const ClearanceChecker* checker_;
  Point2 goal_;
  double tolerance_;
  int cells_x_ = 0;    // the field's width
  int squares_x_ = 0;  // squares per row: width - 1
  int squares_y_ = 0;
  std::vector<std::int8_t> centre_valid_;  // -1 not yet evaluated
  std::vector<bool> reached_;
  bool goal_reached_ = false;
};

// Where a search from `start` should aim so as not to spend its budget on an unreachable goal:
// nullopt to search for the goal itself (it may be reachable, or checks `spacing` apart void
// the guarantee), else the nearest reached point (which equals the start when nothing else is).
std::optional<Point2> detourFor(const ClearanceChecker& checker, Point2 start, Point2 goal,
                                double tolerance, double spacing);

}  // namespace mrpb::ompl_local
