// Scalar helpers of the TEB edges, templated so that they run on double and on Eigen AutoDiff
// scalars alike (g2o_types/penalties.h and the velocity formula of g2o_types/edge_velocity.h).
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include "mrpb/geometry.hpp"

namespace mrpb::teb {

inline double valueOf(double x) { return x; }
template <class D>
double valueOf(const Eigen::AutoDiffScalar<D>& x) {
  return x.value();
}

// A yaw's cosine and sine.
template <class T>
struct CosSin {
  T c, s;
};

// The cosines and sines of the yaws one Problem evaluates: in one evaluation of the band each
// pose's yaw goes through eight to twelve of them (the velocity, acceleration and kinematics
// edges, values and Jacobians), and sincos was 7 % of teb_ipopt's instructions. It returns
// std::cos and std::sin's own results, so nothing changes but the time. One user at a time.
class CosSinMemo {
 public:
  CosSin<double> of(double a) {
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(a);
    Entry& e = entries_[((bits ^ (bits >> 31)) * 0x9E3779B97F4A7C15ULL) >> 58];
    if (e.key != bits) e = {bits, {std::cos(a), std::sin(a)}};
    return e.value;
  }

 private:
  struct Entry {
    std::uint64_t key = 0;  // the bits of 0.0, whose values the entry starts with
    CosSin<double> value{1.0, 0.0};
  };
  std::array<Entry, 64> entries_{};
};

// From `memo` when there is one.
inline CosSin<double> cosSin(double a, CosSinMemo* memo) {
  return memo != nullptr ? memo->of(a) : CosSin<double>{std::cos(a), std::sin(a)};
}

template <class D>
CosSin<Eigen::AutoDiffScalar<D>> cosSin(const Eigen::AutoDiffScalar<D>& a, CosSinMemo*) {
  using std::cos;
  using std::sin;
  return {cos(a), sin(a)};
}

// norm(a) with derivative 1: the wrap is a constant shift.
template <class T>
T wrapAngle(const T& a) {
  const double v = valueOf(a);
  return a + (normalizeAngle(v) - v);
}

// |(dx, dy)|, smoothed so that its gradient exists at 0.
template <class T>
T smoothNorm(const T& dx, const T& dy) {
  using std::sqrt;
  return sqrt(dx * dx + dy * dy + 1e-12);
}

// rho(v, a, b, eps): distance of v outside [a + eps, b - eps].
template <class T>
T penaltyInterval(const T& v, double a, double b, double eps) {
  if (v < a + eps) return T((a + eps) - v);
  if (v <= b - eps) return T(0.0);
  return T(v - (b - eps));
}

template <class T>
T penaltySymmetric(const T& v, double a, double eps) {
  return penaltyInterval(v, -a, a, eps);
}

// rho_b(v, a, eps): how far v is below a + eps.
template <class T>
T penaltyBelow(const T& v, double a, double eps) {
  if (v >= a + eps) return T(0.0);
  return T((a + eps) - v);
}

// x^n for a whole n >= 1, multiplied out left to right.
template <class T>
T wholePower(const T& x, int n) {
  T r = x;
  for (int k = 1; k < n; ++k) r = T(r * x);
  return r;
}

// The exponent p as a whole number in 1..8, for which powNonNegative multiplies out, else 0.
inline int wholeExponent(double p) {
  return p == std::floor(p) && p >= 1.0 && p <= 8.0 ? static_cast<int>(p) : 0;
}

// x^p for x >= 0, by multiplication when p is a small whole number (TEB's exponent 4 is the
// hot case).
template <class T>
T powNonNegative(const T& x, double p) {
  using std::pow;
  const int n = wholeExponent(p);
  return n > 0 ? wholePower(x, n) : T(pow(x, p));
}

// g(x) = x / (1 + |x|), TEB's fast sigmoid for the sign of the motion direction.
template <class T>
T fastSigmoid(const T& x) {
  using std::abs;
  return T(x / (1.0 + abs(x)));
}

// Signed speed of the segment from pose a to pose b (x, y, theta each) in time dt: positive when
// the displacement points along a's heading.
template <class T>
T segmentSpeed(const T* a, const T* b, const T& dt, bool exact_arc_length, CosSinMemo* memo) {
  using std::abs;
  using std::sin;
  const T dx = b[0] - a[0], dy = b[1] - a[1];
  T dist = smoothNorm(dx, dy);
  if (exact_arc_length) {
    const T dtheta = wrapAngle(T(b[2] - a[2]));
    if (valueOf(dtheta) != 0.0) dist = T(abs(dtheta * dist / (2.0 * sin(dtheta / 2.0))));
  }
  const CosSin<T> h = cosSin(a[2], memo);
  return T(dist / dt * fastSigmoid(T(100.0 * (dx * h.c + dy * h.s))));
}

template <class T>
T segmentOmega(const T* a, const T* b, const T& dt) {
  return T(wrapAngle(T(b[2] - a[2])) / dt);
}

// segmentSpeed (exact_arc_length false) and segmentOmega with their derivatives by the
// segment's seven variables [a (x, y, theta), b (x, y, theta), dt], derived by hand: the motion
// edges' Jacobians without AutoDiff. A derivative at the sigmoid's kink (100 p = 0) is AutoDiff's
// there (|u| differentiated as u).
struct SegmentRate {
  double value = 0.0;
  std::array<double, 7> d{};
};

inline SegmentRate segmentSpeedRate(const double* a, const double* b, double dt, CosSinMemo* memo) {
  const auto [c, s] = cosSin(a[2], memo);
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double n = smoothNorm(dx, dy);
  const double p = dx * c + dy * s;  // displacement along a's heading
  const double u = 100.0 * p;
  const double g = fastSigmoid(u);
  const double dg_dp = 100.0 / ((1.0 + std::abs(u)) * (1.0 + std::abs(u)));
  // v = (n / dt) g: dv = g / dt dn + n / dt dg
  const double gn = g / dt / n, nd = n / dt * dg_dp;
  SegmentRate r;
  r.value = n / dt * g;
  r.d = {-gn * dx - nd * c, -gn * dy - nd * s, nd * (dy * c - dx * s),
         gn * dx + nd * c,  gn * dy + nd * s,  0.0,
         -r.value / dt};
  return r;
}

inline SegmentRate segmentOmegaRate(const double* a, const double* b, double dt) {
  SegmentRate r;
  r.value = wrapAngle(b[2] - a[2]) / dt;
  r.d = {0.0, 0.0, -1.0 / dt, 0.0, 0.0, 1.0 / dt, -r.value / dt};
  return r;
}

// The derivative of penaltyInterval(v, a, b, eps) by v: -1 below the interval, +1 above, 0 in.
inline double penaltyIntervalSlope(double v, double a, double b, double eps) {
  if (v < a + eps) return -1.0;
  if (v <= b - eps) return 0.0;
  return 1.0;
}

}  // namespace mrpb::teb
