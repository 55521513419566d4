#include "mrpb/teb/problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mrpb/error.hpp"

namespace mrpb::teb {

namespace {

int poseVariable(int i) { return 4 * i - 3; }
int dtVariable(int i) { return 4 * i; }

}  // namespace

Problem::Problem(const TebConfig& cfg, const Band& band, const ProblemInputs& in,
                 double weight_multiplier)
    : cfg_(cfg), ctx_{cfg, weight_multiplier, &memo_}, n_(band.size()) {
  if (n_ < 3 || band.dts.size() + 1 != band.poses.size()) {
    throw Error("teb problem: the band needs at least 3 poses and one interval between each");
  }
  start_ = band.poses.front();
  goal_ = band.poses.back();
  buildMotionEdges(in.start_velocity);
  buildObstacleEdges(band, in);
  buildViaPointEdges(band, in.via_points);
  buildPreferRotationEdges(in.preferred_turn);
}

void Problem::buildMotionEdges(const Twist2& start_velocity) {
  for (int i = 0; i < n_ - 1; ++i) {
    velocity_.push_back(VelocityEdge{{}, i});
    kinematics_.push_back(KinematicsEdge{{}, i});
    time_optimal_.push_back(TimeOptimalEdge{{}, i});
    if (cfg_.weight_shortest_path > 0.0) shortest_path_.push_back(ShortestPathEdge{{}, i});
  }
  for (int i = 0; i < n_ - 2; ++i) acceleration_.push_back(AccelerationEdge{{}, i});
  boundary_acceleration_.push_back(
      BoundaryAccelerationEdge{{}, 0, /*at_start=*/true, start_velocity.v, start_velocity.omega});
  if (!cfg_.free_goal_vel) {
    boundary_acceleration_.push_back(
        BoundaryAccelerationEdge{{}, n_ - 2, /*at_start=*/false, 0.0, 0.0});
  }
}

void Problem::buildObstacleEdges(const Band& band, const ProblemInputs& in) {
  const AssociationDef def{cfg_.min_obstacle_dist, cfg_.obstacle_association_force_inclusion_factor,
                           cfg_.obstacle_association_cutoff_factor};
  obstacle_.terms = ObstacleEdge::TermsDef::of(cfg_);
  obstacle_.weights = ObstacleEdge{}.weights(ctx_);
  obstacle_.reach_sq = std::pow(ObstacleEdge::reach(cfg_), 2) * (1.0 + 1e-9);
  std::vector<ObstacleColumns::Run>& runs = obstacle_.runs;
  for (const ObstacleLink& link : associateObstacles(band, in.obstacles, def)) {
    const int v = poseVariable(link.pose);
    if (runs.empty() || runs.back().variable != v) runs.push_back({v, 0});
    obstacle_.x.push_back(in.obstacles[link.obstacle].x);
    obstacle_.y.push_back(in.obstacles[link.obstacle].y);
    runs.back().end = static_cast<int>(obstacle_.x.size());
  }
  obstacle_.distance.resize(obstacle_.x.size());
  obstacle_.inverse_distance.resize(obstacle_.x.size());
  if (!cfg_.include_dynamic_obstacles) return;
  for (const MovingObstacle& m : in.moving) {
    double time = band.dts[0];
    for (int i = 1; i < n_ - 1; ++i) {
      dynamic_obstacle_.push_back(DynamicObstacleEdge{{}, i, m, time});
      time += band.dts[i];
    }
  }
}

void Problem::buildViaPointEdges(const Band& band, std::span<const Vec2> via_points) {
  for (const Vec2& via : via_points) {
    int nearest = 0;
    double best = std::numeric_limits<double>::max();
    for (int i = 0; i < n_; ++i) {
      const double d = std::hypot(band.poses[i].x - via.x, band.poses[i].y - via.y);
      if (d < best) {
        best = d;
        nearest = i;
      }
    }
    // As TEB with unordered via-points: behind the goal moves to the pose before it; at or
    // before the start is skipped.
    nearest = std::min(nearest, n_ - 2);
    if (nearest < 1) continue;
    via_point_.push_back(ViaPointEdge{{}, nearest, via});
  }
}

// As TEB: the first three segments only, and none without a direction or a weight.
void Problem::buildPreferRotationEdges(int turn) {
  if (turn == 0 || cfg_.weight_prefer_rotdir == 0.0) return;
  for (int i = 0; i < n_ - 1 && i < 3; ++i) prefer_rotation_.push_back({{}, i, turn > 0 ? 1 : -1});
}

std::vector<double> Problem::variables(const Band& band) const {
  std::vector<double> z(numVariables());
  for (int i = 0; i < n_ - 1; ++i) z[dtVariable(i)] = band.dts[i];
  for (int i = 1; i < n_ - 1; ++i) {
    const Pose2& p = band.poses[i];
    z[poseVariable(i)] = p.x;
    z[poseVariable(i) + 1] = p.y;
    z[poseVariable(i) + 2] = p.theta;
  }
  return z;
}

std::vector<double> Problem::lowerBounds() const {
  std::vector<double> lb(numVariables(), -std::numeric_limits<double>::infinity());
  for (int i = 0; i < n_ - 1; ++i) lb[dtVariable(i)] = cfg_.dt_min;
  return lb;
}

void Problem::store(const double* z, Band& band) const {
  band.poses.resize(n_);
  band.dts.resize(n_ - 1);
  band.poses.front() = start_;
  band.poses.back() = goal_;
  for (int i = 0; i < n_ - 1; ++i) band.dts[i] = z[dtVariable(i)];
  for (int i = 1; i < n_ - 1; ++i) {
    const double* s = z + poseVariable(i);
    band.poses[i] = {s[0], s[1], normalizeAngle(s[2])};
  }
}

template <class E>
void Problem::gather(const E& edge, const double* z, double* x, int* index) const {
  int k = 0;
  for (int p : edge.poses()) {
    const bool fixed = p == 0 || p == n_ - 1;
    const Pose2& f = p == 0 ? start_ : goal_;
    for (int c = 0; c < 3; ++c, ++k) {
      index[k] = fixed ? -1 : poseVariable(p) + c;
      x[k] = fixed ? (c == 0 ? f.x : c == 1 ? f.y : f.theta) : z[index[k]];
    }
  }
  for (int t : edge.dts()) {
    index[k] = dtVariable(t);
    x[k] = z[index[k]];
    ++k;
  }
}

template <class E>
double Problem::accumulate(const std::vector<E>& edges, const double* z, double* grad,
                           double* hessian_band) const {
  constexpr int N = E::kVars;
  constexpr int kStride = kBandwidth + 1;
  double f = 0.0;
  double x[N];
  int index[N];
  for (const E& edge : edges) {
    gather(edge, z, x, index);
    const typename E::Weights w = edge.weights(ctx_);
    const auto ev = edge.template error<double>(x, ctx_);
    double fe = 0.0;
    for (int d = 0; d < E::kDim; ++d) fe += w[d] * ev[d] * ev[d];
    f += fe;
    // The gradient 2 w e J vanishes with e; only the Gauss-Newton term needs J of a zero error,
    // and not even that when the error is a penalty.
    if (grad == nullptr || (fe == 0.0 && (hessian_band == nullptr || E::kPenaltyOnly))) continue;
    const typename E::Jacobian jac = jacobianOf(edge, x, ctx_);
    for (int d = 0; d < E::kDim; ++d) {
      const double ed = ev[d];
      const auto& jd = jac[d];
      if (ed == 0.0 && std::all_of(jd.begin(), jd.end(), [](double j) { return j == 0.0; })) {
        continue;
      }
      // The products are grouped as (2 w e) J_k and (2 w J_k) J_l, left to right as written out.
      const double ge = 2.0 * w[d] * ed;
      for (int k = 0; k < N; ++k) {
        if (index[k] < 0) continue;
        grad[index[k]] += ge * jd[k];
        if (hessian_band == nullptr) continue;
        const double hk = 2.0 * w[d] * jd[k];
        double* const row = hessian_band + index[k] * kStride + index[k];  // row[-c]: column c
        for (int l = 0; l < N; ++l) {
          if (index[l] < 0 || index[l] > index[k]) continue;
          row[-index[l]] += hk * jd[l];
        }
      }
    }
  }
  return f;
}

// The obstacle edges' share of evaluate() without the generic gather and AutoDiff (they are most
// edges in narrow passages): pose i's (x, y) only, zero beyond ObstacleEdge::reach. The square
// roots and divisions come first, in loops of their own that the compiler vectorises (inside the
// edge loop they were one sqrtsd and one divsd per edge). The edges come pose by pose
// (associateObstacles), and each pose's run is summed in registers and added to the gradient and
// Hessian once.
double Problem::accumulateObstacles(const double* z, double* grad, double* hessian_band) const {
  constexpr int kStride = kBandwidth + 1;
  // Locals: the stores into grad and hessian_band cannot alias them, so the compiler keeps the
  // parameters in registers instead of reloading them for every edge.
  const ObstacleEdge::TermsDef terms_def = obstacle_.terms;
  const double reach_sq = obstacle_.reach_sq;
  const ObstacleEdge::Weights w = obstacle_.weights;
  const double* const ox = obstacle_.x.data();
  const double* const oy = obstacle_.y.data();
  double* const distance = obstacle_.distance.data();
  double* const inverse = obstacle_.inverse_distance.data();
  double f = 0.0;
  int begin = 0;
  for (const ObstacleColumns::Run& run : obstacle_.runs) {
    const int v = run.variable, end = run.end;
    const double px = z[v], py = z[v + 1];
    for (int k = begin; k < end; ++k) {
      const double dx = px - ox[k], dy = py - oy[k];
      distance[k] = std::sqrt(dx * dx + dy * dy + 1e-12);  // smoothNorm
    }
    if (grad != nullptr) {
      for (int k = begin; k < end; ++k) inverse[k] = 1.0 / distance[k];
    }
    double gx = 0.0, gy = 0.0, hxx = 0.0, hyy = 0.0, hxy = 0.0;
    for (int k = begin; k < end; ++k) {
      const double dx = px - ox[k], dy = py - oy[k];
      if (dx * dx + dy * dy + 1e-12 >= reach_sq) continue;
      const ObstacleEdge::Terms t = ObstacleEdge::terms(distance[k], terms_def);
      f += w[0] * t.e0 * t.e0 + w[1] * t.e1 * t.e1;
      if (grad == nullptr) continue;
      const double ux = dx * inverse[k], uy = dy * inverse[k];  // dd/dx, dd/dy
      const double g = 2.0 * (w[0] * t.e0 * t.de0 + w[1] * t.e1 * t.de1);
      const double h = 2.0 * (w[0] * t.de0 * t.de0 + w[1] * t.de1 * t.de1);
      gx += g * ux;
      gy += g * uy;
      hxx += h * ux * ux;
      hyy += h * uy * uy;
      hxy += h * uy * ux;
    }
    begin = end;
    if (grad == nullptr) continue;
    grad[v] += gx;
    grad[v + 1] += gy;
    if (hessian_band == nullptr) continue;
    hessian_band[v * kStride] += hxx;
    hessian_band[(v + 1) * kStride] += hyy;
    hessian_band[(v + 1) * kStride + 1] += hxy;
  }
  return f;
}

double Problem::evaluate(const double* z, double* grad, double* hessian_band) const {
  const int nv = numVariables();
  if (grad != nullptr) std::fill(grad, grad + nv, 0.0);
  if (hessian_band != nullptr) std::fill(hessian_band, hessian_band + nv * (kBandwidth + 1), 0.0);
  double f = 0.0;
  f += accumulate(velocity_, z, grad, hessian_band);
  f += accumulate(acceleration_, z, grad, hessian_band);
  f += accumulate(boundary_acceleration_, z, grad, hessian_band);
  f += accumulate(kinematics_, z, grad, hessian_band);
  f += accumulate(time_optimal_, z, grad, hessian_band);
  f += accumulate(shortest_path_, z, grad, hessian_band);
  f += accumulateObstacles(z, grad, hessian_band);
  f += accumulate(dynamic_obstacle_, z, grad, hessian_band);
  f += accumulate(via_point_, z, grad, hessian_band);
  f += accumulate(prefer_rotation_, z, grad, hessian_band);
  return f;
}

int Problem::hessianNonZeros() const {
  int nnz = 0;
  for (int r = 0; r < numVariables(); ++r) nnz += std::min(r, kBandwidth) + 1;
  return nnz;
}

void Problem::hessianStructure(int* rows, int* cols) const {
  int k = 0;
  for (int r = 0; r < numVariables(); ++r) {
    for (int c = std::max(0, r - kBandwidth); c <= r; ++c, ++k) {
      rows[k] = r;
      cols[k] = c;
    }
  }
}

void Problem::packHessian(const double* hessian_band, double* values) const {
  int k = 0;
  for (int r = 0; r < numVariables(); ++r) {
    for (int c = std::max(0, r - kBandwidth); c <= r; ++c) {
      values[k++] = hessian_band[r * (kBandwidth + 1) + r - c];
    }
  }
}

int Problem::edgeCount() const {
  return static_cast<int>(velocity_.size() + acceleration_.size() + boundary_acceleration_.size() +
                          kinematics_.size() + time_optimal_.size() + shortest_path_.size() +
                          obstacle_.x.size() + dynamic_obstacle_.size() + via_point_.size() +
                          prefer_rotation_.size());
}

}  // namespace mrpb::teb
