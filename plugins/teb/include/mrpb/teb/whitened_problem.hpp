// The band problem in the variables teb_nlopt hands NLopt: whitened by a damped Gauss-Newton
// metric, so that a unit step from the origin is the Levenberg-Marquardt step there.
//
// Two changes of variables, z -> w -> y:
//  - each interval dt becomes u = log(dt - dt_min) (the poses stay). A step in u scales dt, so no
//    step takes it to or past its bound, where v = ds/dt and the accelerations blow up; the bound
//    is gone, and with it the only constraint.
//  - w = w0 + T y with T = L^-T D^-1/2, where L D L^T = S (H + lambda I) S is the damped
//    Gauss-Newton Hessian at the origin z0 in w (S = dz/dw, diagonal). Then T^T (S (H + lambda I)
//    S) T = I: the model f0 + g y + |y|^2 / 2 is the Levenberg-Marquardt model, minimised at
//    y = -g.
// One metric is one Problem evaluation with the Hessian plus one band factorisation.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "mrpb/teb/problem.hpp"

namespace mrpb::teb {

class WhitenedProblem {
 public:
  // The metric at z (f, gradient, Hessian, factorisation). False when the damped matrix has a
  // non-positive pivot (it cannot, for lambda > 0, unless the evaluation is not finite).
  bool reset(const Problem& problem, const double* z, double damping);

  // f at y and, with `grad`, its gradient in y. The origin y = 0 is answered from the metric's
  // evaluation; every other point is one Problem evaluation, and a candidate for recenter() when
  // its gradient was asked for (NLopt's gradient-based algorithms always ask).
  double evaluate(const double* y, double* grad);
  // Problem evaluations since reset(), the metric's included.
  int evaluations() const { return evaluations_; }

  // The gain ratio of the first point evaluated since reset(): the decrease of f over the
  // decrease the model predicted for that step (NaN before that point). When the first point is
  // the unit step, this is Levenberg-Marquardt's gain ratio.
  double firstStepGain() const { return first_gain_; }
  // Moves the origin to the best point evaluated since reset(), when it improved on the origin.
  // The metric stays.
  void recenter();
  double originValue() const { return f0_; }
  // z at y (at the origin when y is null).
  void point(const double* y, double* z) const;

 private:
  void step(const double* y, double* out) const;  // T y
  void toVariables(const double* w, double* z) const;
  void pointVia(const double* y, double* w, double* z) const;  // w(y) into w, z(y) into z
  double predictedDecrease(const double* y);  // -(g y + |y|^2 / 2), g the gradient in y at 0

  const Problem* problem_ = nullptr;
  std::vector<double> lower_, factors_, scale_;  // scale_: D^-1/2
  std::vector<double> w0_, grad0_;               // the origin, and the gradient in w there
  double f0_ = 0.0;
  std::vector<double> w_, z_, step_;  // scratch
  double best_f_ = std::numeric_limits<double>::infinity();
  std::vector<double> best_y_, best_grad_;
  double first_gain_ = std::nan("");
  int evaluations_ = 0;
};

}  // namespace mrpb::teb
