#include "mrpb/teb/whitened_problem.hpp"

#include <algorithm>
#include <cmath>

#include "mrpb/teb/band_ldlt.hpp"

namespace mrpb::teb {

namespace {

constexpr int kBandwidth = Problem::kBandwidth;
constexpr int kStride = kBandwidth + 1;

bool bounded(double lower) { return std::isfinite(lower); }

}  // namespace

bool WhitenedProblem::reset(const Problem& problem, const double* z, double damping) {
  problem_ = &problem;
  lower_ = problem.lowerBounds();
  const int n = problem.numVariables();
  w0_.assign(z, z + n);
  std::vector<double>& dz_dw = w_;  // free until evaluate()
  dz_dw.assign(n, 1.0);
  for (int r = 0; r < n; ++r) {
    if (!bounded(lower_[r])) continue;
    // A start on the bound (allowed, if never produced here) sits just inside it.
    dz_dw[r] = std::max(z[r] - lower_[r], 1e-9 * lower_[r]);
    w0_[r] = std::log(dz_dw[r]);
  }
  grad0_.resize(n);
  factors_.resize(static_cast<std::size_t>(n) * kStride);
  f0_ = problem.evaluate(z, grad0_.data(), factors_.data());
  for (int r = 0; r < n; ++r) {
    grad0_[r] *= dz_dw[r];
    factors_[r * kStride] += damping;
    for (int c = std::max(0, r - kBandwidth); c <= r; ++c)
      factors_[r * kStride + r - c] *= dz_dw[r] * dz_dw[c];
  }
  evaluations_ = 1;
  best_f_ = std::numeric_limits<double>::infinity();
  first_gain_ = std::nan("");
  best_y_.resize(n);
  best_grad_.resize(n);
  z_.resize(n);
  step_.resize(n);
  scale_.resize(n);
  if (!std::isfinite(f0_) || factorBandLdlt(n, kBandwidth, factors_.data()).singular) return false;
  for (int r = 0; r < n; ++r) {
    const double d = factors_[r * kStride];
    if (!(d > 0.0)) return false;
    scale_[r] = 1.0 / std::sqrt(d);
  }
  return true;
}

void WhitenedProblem::step(const double* y, double* out) const {
  const int n = static_cast<int>(w0_.size());
  for (int r = 0; r < n; ++r) out[r] = y[r] * scale_[r];
  solveBandLowerTransposed(n, kBandwidth, factors_.data(), out);
}

void WhitenedProblem::toVariables(const double* w, double* z) const {
  for (std::size_t r = 0; r < w0_.size(); ++r)
    z[r] = bounded(lower_[r]) ? lower_[r] + std::exp(w[r]) : w[r];
}

double WhitenedProblem::evaluate(const double* y, double* grad) {
  const int n = static_cast<int>(w0_.size());
  double f = f0_;
  if (std::all_of(y, y + n, [](double v) { return v == 0.0; })) {
    if (grad != nullptr) std::copy(grad0_.begin(), grad0_.end(), grad);
  } else {
    ++evaluations_;
    pointVia(y, w_.data(), z_.data());
    f = problem_->evaluate(z_.data(), grad, nullptr);
    if (evaluations_ == 2) first_gain_ = (f0_ - f) / predictedDecrease(y);
    if (grad == nullptr) return f;
    for (int r = 0; r < n; ++r)
      if (bounded(lower_[r])) grad[r] *= z_[r] - lower_[r];  // dz/du = exp(u)
    if (f < best_f_) {
      best_f_ = f;
      std::copy(y, y + n, best_y_.begin());
      std::copy(grad, grad + n, best_grad_.begin());
    }
  }
  if (grad == nullptr) return f;
  solveBandLower(n, kBandwidth, factors_.data(), grad);
  for (int r = 0; r < n; ++r) grad[r] *= scale_[r];
  return f;
}

double WhitenedProblem::predictedDecrease(const double* y) {
  const int n = static_cast<int>(w0_.size());
  std::vector<double>& g = step_;
  g = grad0_;
  solveBandLower(n, kBandwidth, factors_.data(), g.data());
  double decrease = 0.0;
  for (int r = 0; r < n; ++r) decrease -= g[r] * scale_[r] * y[r] + 0.5 * y[r] * y[r];
  return decrease;
}

void WhitenedProblem::recenter() {
  if (!(best_f_ < f0_)) return;
  const int n = static_cast<int>(w0_.size());
  step(best_y_.data(), w_.data());
  for (int r = 0; r < n; ++r) w0_[r] += w_[r];  // exactly the w the best point was evaluated at
  f0_ = best_f_;
  grad0_.swap(best_grad_);
  best_f_ = std::numeric_limits<double>::infinity();
}

void WhitenedProblem::pointVia(const double* y, double* w, double* z) const {
  step(y, w);
  for (std::size_t r = 0; r < w0_.size(); ++r) w[r] += w0_[r];
  toVariables(w, z);
}

void WhitenedProblem::point(const double* y, double* z) const {
  if (y == nullptr) {
    toVariables(w0_.data(), z);
    return;
  }
  std::vector<double> w(w0_.size());
  pointVia(y, w.data(), z);
}

}  // namespace mrpb::teb
