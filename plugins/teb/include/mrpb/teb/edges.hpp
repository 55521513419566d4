// The edges (cost terms) of the band, after teb_local_planner's g2o_types. Each edge reads a few
// band poses and intervals, laid out in its local vector x as [poses (x, y, theta)..., dts...],
// and returns its error vector e; the objective adds w_k e_k^2 over components k. The error is
// templated so that it runs on double and on Eigen AutoDiff scalars (edgeJacobian), except for
// the obstacle edge's hot path, which Problem evaluates from its hand-derived terms().
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "mrpb/teb/config.hpp"
#include "mrpb/teb/edge_math.hpp"
#include "mrpb/teb/obstacles.hpp"

namespace mrpb::teb {

// Shared inputs of all edges of one optimisation round.
struct EdgeContext {
  const TebConfig& cfg;
  double obstacle_weight_multiplier = 1.0;  // m of the outer loop
  CosSinMemo* memo = nullptr;               // the yaws' cos and sin, when the caller keeps one
};

// The Jacobian of edge.error at x by Eigen AutoDiff (defined below the edges).
template <class E>
typename E::Jacobian edgeJacobian(const E& edge, const double* x, const EdgeContext& c);

// PenaltyOnly: every error component is a penalty (rho, rho_b), which is flat wherever it is
// zero; so a zero error has a zero Jacobian, and evaluate skips it.
template <int Poses, int Dts, int Dim, bool PenaltyOnly = false>
struct EdgeShape {
  static constexpr bool kPenaltyOnly = PenaltyOnly;
  static constexpr int kPoses = Poses;
  static constexpr int kDts = Dts;
  static constexpr int kVars = 3 * Poses + Dts;
  static constexpr int kDim = Dim;
  template <class T>
  using Error = std::array<T, Dim>;
  using Weights = std::array<double, Dim>;
  using Jacobian = std::array<std::array<double, kVars>, Dim>;  // [component][variable]
};

// Velocity limits on segment i: [rho(v, -max_vel_x_backwards, max_vel_x), rho_s(omega)].
struct VelocityEdge : EdgeShape<2, 1, 2, true> {
  int i = 0;
  std::array<int, 2> poses() const { return {i, i + 1}; }
  std::array<int, 1> dts() const { return {i}; }
  Weights weights(const EdgeContext& c) const {
    return {c.cfg.weight_max_vel_x, c.cfg.weight_max_vel_theta};
  }
  template <class T>
  Error<T> error(const T* x, const EdgeContext& c) const {
    const TebConfig& g = c.cfg;
    const T v = segmentSpeed(x, x + 3, x[6], g.exact_arc_length, c.memo);
    const T w = segmentOmega(x, x + 3, x[6]);
    return {penaltyInterval(v, -g.max_vel_x_backwards, g.max_vel_x, g.penalty_epsilon),
            penaltySymmetric(w, g.max_vel_theta, g.penalty_epsilon)};
  }
  // By hand from the segment rates; AutoDiff with exact_arc_length.
  Jacobian jacobian(const double* x, const EdgeContext& c) const {
    const TebConfig& g = c.cfg;
    if (g.exact_arc_length) return edgeJacobian(*this, x, c);
    const SegmentRate v = segmentSpeedRate(x, x + 3, x[6], c.memo);
    const SegmentRate w = segmentOmegaRate(x, x + 3, x[6]);
    const double sv =
        penaltyIntervalSlope(v.value, -g.max_vel_x_backwards, g.max_vel_x, g.penalty_epsilon);
    const double sw =
        penaltyIntervalSlope(w.value, -g.max_vel_theta, g.max_vel_theta, g.penalty_epsilon);
    Jacobian j;
    for (int k = 0; k < kVars; ++k) {
      j[0][k] = sv * v.d[k];
      j[1][k] = sw * w.d[k];
    }
    return j;
  }
};

// Acceleration limits over segments i and i+1: a = 2 (v2 - v1) / (dt_i + dt_{i+1}).
struct AccelerationEdge : EdgeShape<3, 2, 2, true> {
  int i = 0;
  std::array<int, 3> poses() const { return {i, i + 1, i + 2}; }
  std::array<int, 2> dts() const { return {i, i + 1}; }
  Weights weights(const EdgeContext& c) const {
    return {c.cfg.weight_acc_lim_x, c.cfg.weight_acc_lim_theta};
  }
  template <class T>
  Error<T> error(const T* x, const EdgeContext& c) const {
    const TebConfig& g = c.cfg;
    const T& dt1 = x[9];
    const T& dt2 = x[10];
    const T v1 = segmentSpeed(x, x + 3, dt1, g.exact_arc_length, c.memo);
    const T v2 = segmentSpeed(x + 3, x + 6, dt2, g.exact_arc_length, c.memo);
    const T w1 = segmentOmega(x, x + 3, dt1);
    const T w2 = segmentOmega(x + 3, x + 6, dt2);
    const T acc = T(2.0 * (v2 - v1) / (dt1 + dt2));
    const T alpha = T(2.0 * (w2 - w1) / (dt1 + dt2));
    return {penaltySymmetric(acc, g.acc_lim_x, g.penalty_epsilon),
            penaltySymmetric(alpha, g.acc_lim_theta, g.penalty_epsilon)};
  }
  // By hand from the segment rates; AutoDiff with exact_arc_length.
  Jacobian jacobian(const double* x, const EdgeContext& c) const {
    const TebConfig& g = c.cfg;
    if (g.exact_arc_length) return edgeJacobian(*this, x, c);
    // Segment 1 reads [pose 0, pose 1, dt1], segment 2 [pose 1, pose 2, dt2].
    static constexpr std::array<int, 7> kFirst = {0, 1, 2, 3, 4, 5, 9};
    static constexpr std::array<int, 7> kSecond = {3, 4, 5, 6, 7, 8, 10};
    const double sum = x[9] + x[10];
    const SegmentRate rates[2][2] = {
        {segmentSpeedRate(x, x + 3, x[9], c.memo), segmentSpeedRate(x + 3, x + 6, x[10], c.memo)},
        {segmentOmegaRate(x, x + 3, x[9]), segmentOmegaRate(x + 3, x + 6, x[10])}};
    const double limits[2] = {g.acc_lim_x, g.acc_lim_theta};
    Jacobian j{};
    for (int d = 0; d < 2; ++d) {
      // a = 2 (r2 - r1) / (dt1 + dt2): da = 2 (dr2 - dr1) / sum - a / sum (ddt1 + ddt2)
      const SegmentRate& r1 = rates[d][0];
      const SegmentRate& r2 = rates[d][1];
      const double a = 2.0 * (r2.value - r1.value) / sum;
      const double slope = penaltyIntervalSlope(a, -limits[d], limits[d], g.penalty_epsilon);
      if (slope == 0.0) continue;
      const double f = slope * 2.0 / sum;
      for (int k = 0; k < 7; ++k) {
        j[d][kFirst[k]] -= f * r1.d[k];
        j[d][kSecond[k]] += f * r2.d[k];
      }
      j[d][9] -= slope * a / sum;
      j[d][10] -= slope * a / sum;
    }
    return j;
  }
};

// Acceleration from a given velocity at one end of segment i: at the start the measured robot
// velocity, a = (v - v_start) / dt_0; at the goal the goal velocity, a = (v_goal - v) / dt.
struct BoundaryAccelerationEdge : EdgeShape<2, 1, 2, true> {
  int i = 0;
  bool at_start = true;
  double v = 0.0;      // m/s, the given velocity
  double omega = 0.0;  // rad/s
  std::array<int, 2> poses() const { return {i, i + 1}; }
  std::array<int, 1> dts() const { return {i}; }
  Weights weights(const EdgeContext& c) const {
    return {c.cfg.weight_acc_lim_x, c.cfg.weight_acc_lim_theta};
  }
  template <class T>
  Error<T> error(const T* x, const EdgeContext& c) const {
    const TebConfig& g = c.cfg;
    const T vs = segmentSpeed(x, x + 3, x[6], g.exact_arc_length, c.memo);
    const T ws = segmentOmega(x, x + 3, x[6]);
    const double sign = at_start ? 1.0 : -1.0;
    const T acc = T(sign * (vs - v) / x[6]);
    const T alpha = T(sign * (ws - omega) / x[6]);
    return {penaltySymmetric(acc, g.acc_lim_x, g.penalty_epsilon),
            penaltySymmetric(alpha, g.acc_lim_theta, g.penalty_epsilon)};
  }
  // By hand from the segment rates; AutoDiff with exact_arc_length.
  Jacobian jacobian(const double* x, const EdgeContext& c) const {
    const TebConfig& g = c.cfg;
    if (g.exact_arc_length) return edgeJacobian(*this, x, c);
    const double sign = at_start ? 1.0 : -1.0;
    const double dt = x[6];
    const SegmentRate rates[2] = {segmentSpeedRate(x, x + 3, dt, c.memo),
                                  segmentOmegaRate(x, x + 3, dt)};
    const double given[2] = {v, omega};
    const double limits[2] = {g.acc_lim_x, g.acc_lim_theta};
    Jacobian j{};
    for (int d = 0; d < 2; ++d) {
      // a = sign (r - given) / dt: da = sign dr / dt - a / dt ddt
      const double a = sign * (rates[d].value - given[d]) / dt;
      const double slope = penaltyIntervalSlope(a, -limits[d], limits[d], g.penalty_epsilon);
      for (int k = 0; k < kVars; ++k) j[d][k] = slope * sign * rates[d].d[k] / dt;
      j[d][6] -= slope * a / dt;
    }
    return j;
  }
};

// Differential-drive kinematics on segment i: [non-holonomic residual, forward drive]. TEB's
// first component is the absolute value of the residual; its square, gradient and Gauss-Newton
// term are the same for the signed residual used here.
struct KinematicsEdge : EdgeShape<2, 0, 2> {
  int i = 0;
  std::array<int, 2> poses() const { return {i, i + 1}; }
  std::array<int, 0> dts() const { return {}; }
  Weights weights(const EdgeContext& c) const {
    return {c.cfg.weight_kinematics_nh, c.cfg.weight_kinematics_forward_drive};
  }
  template <class T>
  Error<T> error(const T* x, const EdgeContext& c) const {
    const T dx = x[3] - x[0], dy = x[4] - x[1];
    const auto [c1, s1] = cosSin(x[2], c.memo);
    const auto [c2, s2] = cosSin(x[5], c.memo);
    const T nh = T((c1 + c2) * dy - (s1 + s2) * dx);
    return {nh, penaltyBelow(T(dx * c1 + dy * s1), 0.0, 0.0)};
  }
  // By hand.
  Jacobian jacobian(const double* x, const EdgeContext& c) const {
    const double dx = x[3] - x[0], dy = x[4] - x[1];
    const auto [c1, s1] = cosSin(x[2], c.memo);
    const auto [c2, s2] = cosSin(x[5], c.memo);
    const double cs = c1 + c2, ss = s1 + s2;
    // penaltyBelow(p, 0, 0) = -p while p < 0: slope -1 there, else 0.
    const double slope = dx * c1 + dy * s1 < 0.0 ? -1.0 : 0.0;
    Jacobian j;
    j[0] = {ss, -cs, -s1 * dy - c1 * dx, -ss, cs, -s2 * dy - c2 * dx};
    j[1] = {-slope * c1, -slope * s1, slope * (dy * c1 - dx * s1), slope * c1, slope * s1, 0.0};
    return j;
  }
};

// Time optimality: e = dt_i.
struct TimeOptimalEdge : EdgeShape<0, 1, 1> {
  int i = 0;
  std::array<int, 0> poses() const { return {}; }
  std::array<int, 1> dts() const { return {i}; }
  Weights weights(const EdgeContext& c) const { return {c.cfg.weight_optimaltime}; }
  template <class T>
  Error<T> error(const T* x, const EdgeContext&) const {
    return {x[0]};
  }
};

// Shortest path: e = |p_{i+1} - p_i|.
struct ShortestPathEdge : EdgeShape<2, 0, 1> {
  int i = 0;
  std::array<int, 2> poses() const { return {i, i + 1}; }
  std::array<int, 0> dts() const { return {}; }
  Weights weights(const EdgeContext& c) const { return {c.cfg.weight_shortest_path}; }
  template <class T>
  Error<T> error(const T* x, const EdgeContext&) const {
    return {smoothNorm(T(x[3] - x[0]), T(x[4] - x[1]))};
  }
};

// A point obstacle at pose i (point footprint): [obstacle term with obstacle_cost_exponent,
// inflation term], weights (w_obstacle * m, w_inflation).
struct ObstacleEdge : EdgeShape<1, 0, 2, true> {
  int i = 0;
  Vec2 obstacle;
  std::array<int, 1> poses() const { return {i}; }
  std::array<int, 0> dts() const { return {}; }
  Weights weights(const EdgeContext& c) const {
    return {c.cfg.weight_obstacle * c.obstacle_weight_multiplier, c.cfg.weight_inflation};
  }
  template <class T>
  Error<T> error(const T* x, const EdgeContext& c) const {
    const TebConfig& g = c.cfg;
    const T d = smoothNorm(T(x[0] - obstacle.x), T(x[1] - obstacle.y));
    T e0 = penaltyBelow(d, g.min_obstacle_dist, g.penalty_epsilon);
    if (g.obstacle_cost_exponent != 1.0 && g.min_obstacle_dist > 0.0 && valueOf(e0) > 0.0) {
      e0 = T(g.min_obstacle_dist *
             powNonNegative(T(e0 / g.min_obstacle_dist), g.obstacle_cost_exponent));
    }
    const T e1 =
        g.inflation_dist > g.min_obstacle_dist ? penaltyBelow(d, g.inflation_dist, 0.0) : T(0.0);
    return {e0, e1};
  }
  // Both terms as functions of the distance d, with their derivatives by d, by hand: in narrow
  // passages there are ~50 of these edges per pose and their AutoDiff was half of plan()'s
  // instructions (callgrind), so Problem evaluates them in its own loop from these.
  struct Terms {
    double e0 = 0.0, e1 = 0.0;    // the error
    double de0 = 0.0, de1 = 0.0;  // its derivative by d
  };
  // The parameters of terms(), with the cases of the exponent and the inflation decided once
  // per round rather than per edge.
  struct TermsDef {
    double min_dist, epsilon, inflation, exponent;
    bool raised;    // obstacle_cost_exponent != 1 (and min_dist > 0)
    int q_power;    // exponent - 1 when it is whole in 1..8 (multiplied out), else 0 (pow)
    bool inflated;  // inflation_dist > min_dist
    static TermsDef of(const TebConfig& g) {
      const bool raised = g.obstacle_cost_exponent != 1.0 && g.min_obstacle_dist > 0.0;
      return {g.min_obstacle_dist,
              g.penalty_epsilon,
              g.inflation_dist,
              g.obstacle_cost_exponent,
              raised,
              wholeExponent(g.obstacle_cost_exponent - 1.0),
              g.inflation_dist > g.min_obstacle_dist};
    }
  };
  static Terms terms(double d, const TermsDef& p) {
    Terms t;
    const double r0 = penaltyBelow(d, p.min_dist, p.epsilon);
    if (r0 > 0.0) {
      t.e0 = r0;
      t.de0 = -1.0;
      if (p.raised) {
        // e0 = a q^p with q = r0 / a, so de0/dr0 = p q^(p-1): one division for both.
        const double q = r0 / p.min_dist;
        const double q_p1 =
            p.q_power > 0 ? wholePower(q, p.q_power) : std::pow(q, p.exponent - 1.0);
        t.e0 = p.min_dist * q * q_p1;
        t.de0 = -p.exponent * q_p1;
      }
    }
    if (p.inflated && d < p.inflation) {
      t.e1 = p.inflation - d;
      t.de1 = -1.0;
    }
    return t;
  }
  // Beyond this distance both terms are zero.
  static double reach(const TebConfig& g) {
    return std::max(g.min_obstacle_dist + g.penalty_epsilon, g.inflation_dist);
  }
};

// A moving disc at pose i, predicted at constant velocity to the pose's time t along the band
// (TEB's EdgeDynamicObstacle): distance d = |p - (c + v t)| - r, terms as the static obstacle
// without the exponent, weights (w_dynamic_obstacle * m, w_dynamic_obstacle_inflation).
struct DynamicObstacleEdge : EdgeShape<1, 0, 2, true> {
  int i = 0;
  MovingObstacle obstacle;
  double time = 0.0;  // s from the band start to pose i
  std::array<int, 1> poses() const { return {i}; }
  std::array<int, 0> dts() const { return {}; }
  Weights weights(const EdgeContext& c) const {
    return {c.cfg.weight_dynamic_obstacle * c.obstacle_weight_multiplier,
            c.cfg.weight_dynamic_obstacle_inflation};
  }
  template <class T>
  Error<T> error(const T* x, const EdgeContext& c) const {
    const TebConfig& g = c.cfg;
    const double ox = obstacle.position.x + obstacle.velocity.x * time;
    const double oy = obstacle.position.y + obstacle.velocity.y * time;
    const T d = T(smoothNorm(T(x[0] - ox), T(x[1] - oy)) - obstacle.radius);
    return {penaltyBelow(d, g.min_obstacle_dist, g.penalty_epsilon),
            penaltyBelow(d, g.dynamic_obstacle_inflation_dist, 0.0)};
  }
};

// Oscillation recovery's preferred turning direction on segment i (TEB's EdgePreferRotDir):
// e = rho_b(turn * wrap(theta_{i+1} - theta_i), 0, 0), turn +1 to prefer left, -1 right.
struct PreferRotationEdge : EdgeShape<2, 0, 1, true> {
  int i = 0;
  int turn = 1;
  std::array<int, 2> poses() const { return {i, i + 1}; }
  std::array<int, 0> dts() const { return {}; }
  Weights weights(const EdgeContext& c) const { return {c.cfg.weight_prefer_rotdir}; }
  template <class T>
  Error<T> error(const T* x, const EdgeContext&) const {
    return {penaltyBelow(T(turn * wrapAngle(T(x[5] - x[2]))), 0.0, 0.0)};
  }
};

// A via-point attracting pose i: e = |p_i - via|.
struct ViaPointEdge : EdgeShape<1, 0, 1> {
  int i = 0;
  Vec2 via;
  std::array<int, 1> poses() const { return {i}; }
  std::array<int, 0> dts() const { return {}; }
  Weights weights(const EdgeContext& c) const { return {c.cfg.weight_viapoint}; }
  template <class T>
  Error<T> error(const T* x, const EdgeContext&) const {
    return {smoothNorm(T(x[0] - via.x), T(x[1] - via.y))};
  }
};

// Fixed-size derivative vectors.
template <class E>
typename E::Jacobian edgeJacobian(const E& edge, const double* x, const EdgeContext& c) {
  constexpr int N = E::kVars;
  using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;
  Ad xa[N];
  for (int k = 0; k < N; ++k) xa[k] = Ad(x[k], N, k);
  const auto e = edge.template error<Ad>(xa, c);
  typename E::Jacobian jac;
  for (int d = 0; d < E::kDim; ++d)
    for (int k = 0; k < N; ++k) jac[d][k] = e[d].derivatives()[k];
  return jac;
}

// The edge's own Jacobian where it has one (by hand: the motion edges), else AutoDiff's.
template <class E>
typename E::Jacobian jacobianOf(const E& edge, const double* x, const EdgeContext& c) {
  if constexpr (requires { edge.jacobian(x, c); }) {
    return edge.jacobian(x, c);
  } else {
    return edgeJacobian(edge, x, c);
  }
}

}  // namespace mrpb::teb
