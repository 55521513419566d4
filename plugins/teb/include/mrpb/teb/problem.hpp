// One optimisation round of the band as an unconstrained (bound-constrained) least-squares
// problem f(z) = sum over edges of sum_k w_k e_k(z)^2 (docs/planners/teb.md, "Formulation").
//
// Variables: the interior poses and all intervals, interleaved as
//   z = [dt_0, s_1, dt_1, s_2, ..., s_{n-2}, dt_{n-2}],  s_i = (x, y, theta),
// so pose i sits at 4i - 3 and interval i at 4i; s_0 and s_{n-1} are constants. Every edge then
// spans at most 11 consecutive variables, and the Gauss-Newton Hessian is banded with half
// bandwidth 10.
#pragma once

#include <span>
#include <vector>

#include "mrpb/teb/band.hpp"
#include "mrpb/teb/config.hpp"
#include "mrpb/teb/edges.hpp"
#include "mrpb/teb/obstacles.hpp"

namespace mrpb::teb {

struct ProblemInputs {
  std::span<const Vec2> obstacles;         // static point obstacles
  std::span<const MovingObstacle> moving;  // used when include_dynamic_obstacles
  std::span<const Vec2> via_points;
  Twist2 start_velocity;   // measured, body frame
  int preferred_turn = 0;  // oscillation recovery: +1 left, -1 right, 0 none
};

class Problem {
 public:
  static constexpr int kBandwidth = 10;

  // Builds the edges for `band` (which needs at least 3 poses), associating obstacles to its
  // current poses; `weight_multiplier` scales the obstacle weights.
  Problem(const TebConfig& cfg, const Band& band, const ProblemInputs& in,
          double weight_multiplier);
  Problem(const Problem&) = delete;  // its edge context points at its own memo
  Problem& operator=(const Problem&) = delete;

  int numVariables() const { return 4 * n_ - 7; }
  std::vector<double> variables(const Band& band) const;
  // dt_min for intervals, -infinity for poses.
  std::vector<double> lowerBounds() const;
  // The band with the interior poses and intervals of z (yaws normalised).
  void store(const double* z, Band& band) const;

  // f(z); when given, adds the gradient into grad (numVariables() values, zeroed here) and the
  // Gauss-Newton Hessian sum 2 w J^T J into hessian_band (numVariables() * (kBandwidth + 1)
  // values, zeroed here; entry (r, c), c <= r, at r * (kBandwidth + 1) + r - c). One call at a
  // time: it keeps a memo of the yaws' cos and sin.
  double evaluate(const double* z, double* grad, double* hessian_band) const;

  // The lower triangle of the band as (row, col) pairs, and the band values in that order.
  int hessianNonZeros() const;
  void hessianStructure(int* rows, int* cols) const;
  void packHessian(const double* hessian_band, double* values) const;

  int edgeCount() const;
  int obstacleEdgeCount() const { return static_cast<int>(obstacle_.x.size()); }

 private:
  template <class E>
  double accumulate(const std::vector<E>& edges, const double* z, double* grad,
                    double* hessian_band) const;
  double accumulateObstacles(const double* z, double* grad, double* hessian_band) const;
  template <class E>
  void gather(const E& edge, const double* z, double* x, int* index) const;
  void buildMotionEdges(const Twist2& start_velocity);
  void buildObstacleEdges(const Band& band, const ProblemInputs& in);
  void buildViaPointEdges(const Band& band, std::span<const Vec2> via_points);
  void buildPreferRotationEdges(int turn);

  const TebConfig& cfg_;
  mutable CosSinMemo memo_;
  EdgeContext ctx_;
  int n_;
  Pose2 start_, goal_;
  std::vector<VelocityEdge> velocity_;
  std::vector<AccelerationEdge> acceleration_;
  std::vector<BoundaryAccelerationEdge> boundary_acceleration_;
  std::vector<KinematicsEdge> kinematics_;
  std::vector<TimeOptimalEdge> time_optimal_;
  std::vector<ShortestPathEdge> shortest_path_;
  // The obstacle edges (ObstacleEdge's terms) as columns, pose by pose: most edges in narrow
  // passages, evaluated by accumulateObstacles with their distances in a pass of their own.
  struct ObstacleColumns {
    struct Run {
      int variable;  // the first variable (x) of the pose
      int end;       // its edges are [the previous run's end, end)
    };
    std::vector<Run> runs;
    std::vector<double> x, y;  // the obstacle of each edge
    // The round's parameters of their terms, decided when the edges are built.
    ObstacleEdge::TermsDef terms{};
    ObstacleEdge::Weights weights{};
    double reach_sq = 0.0;  // both terms vanish beyond sqrt(reach_sq)
    mutable std::vector<double> distance, inverse_distance;  // evaluate()'s scratch
  } obstacle_;
  std::vector<DynamicObstacleEdge> dynamic_obstacle_;
  std::vector<ViaPointEdge> via_point_;
  std::vector<PreferRotationEdge> prefer_rotation_;
};

}  // namespace mrpb::teb
