// Small Ipopt problems with known optima for the tests of Ipopt's plumbing: an equality
// constraint (an indefinite KKT matrix) and a non-convex objective (inertia correction).
#pragma once

#include <coin/IpTNLP.hpp>

#include <ctime>
#include <vector>

namespace mrpb::teb::testing {

using Ipopt::Index;
using Ipopt::Number;

// min sum (x_i - i)^2 subject to sum x_i = 1: KKT matrix [2I J^T; J 0] has one negative
// eigenvalue, so the band factorisation must report it.
class ConstrainedSphere final : public Ipopt::TNLP {
 public:
  static constexpr int kN = 4;
  std::vector<double> x;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& s) override {
    n = kN;
    m = 1;
    nnz_jac = kN;
    nnz_h = kN;
    s = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) {
      xl[i] = -1e19;
      xu[i] = 1e19;
    }
    gl[0] = gu[0] = 1.0;
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x0, bool, Number*, Number*, Index, bool,
                          Number*) override {
    for (Index i = 0; i < n; ++i) x0[i] = 0.0;
    return true;
  }
  bool eval_f(Index n, const Number* v, bool, Number& f) override {
    f = 0.0;
    for (Index i = 0; i < n; ++i) f += (v[i] - i) * (v[i] - i);
    return true;
  }
  bool eval_grad_f(Index n, const Number* v, bool, Number* g) override {
    for (Index i = 0; i < n; ++i) g[i] = 2.0 * (v[i] - i);
    return true;
  }
  bool eval_g(Index n, const Number* v, bool, Index, Number* g) override {
    g[0] = 0.0;
    for (Index i = 0; i < n; ++i) g[0] += v[i];
    return true;
  }
  bool eval_jac_g(Index n, const Number*, bool, Index, Index, Index* r, Index* c,
                  Number* values) override {
    for (Index i = 0; i < n; ++i) {
      if (values == nullptr) {
        r[i] = 0;
        c[i] = i;
      } else {
        values[i] = 1.0;
      }
    }
    return true;
  }
  bool eval_h(Index n, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* r, Index* c, Number* values) override {
    for (Index i = 0; i < n; ++i) {
      if (values == nullptr) {
        r[i] = c[i] = i;
      } else {
        values[i] = 2.0 * obj_factor;
      }
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* v, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x.assign(v, v + n);
  }
};

// min (x^2 - 1)^2 + 0.1 x from x = 0.2, where the Hessian 12 x^2 - 4 is negative: Ipopt must
// see the negative pivot and regularise, then reach the minimum near x = -1.
class DoubleWell final : public Ipopt::TNLP {
 public:
  std::vector<double> x;
  double busy_seconds = 0.0;  // CPU time the first eval_f spends, for the clock tests

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& s) override {
    n = 1;
    m = 0;
    nnz_jac = 0;
    nnz_h = 1;
    s = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* xl, Number* xu, Index, Number*, Number*) override {
    xl[0] = -3.0;
    xu[0] = 3.0;
    return true;
  }
  bool get_starting_point(Index, bool, Number* x0, bool, Number*, Number*, Index, bool,
                          Number*) override {
    x0[0] = 0.2;
    return true;
  }
  bool eval_f(Index, const Number* v, bool, Number& f) override {
    const std::clock_t until =
        std::clock() + static_cast<std::clock_t>(busy_seconds * CLOCKS_PER_SEC);
    busy_seconds = 0.0;
    while (std::clock() < until) {
    }
    f = (v[0] * v[0] - 1.0) * (v[0] * v[0] - 1.0) + 0.1 * v[0];
    return true;
  }
  bool eval_grad_f(Index, const Number* v, bool, Number* g) override {
    g[0] = 4.0 * v[0] * (v[0] * v[0] - 1.0) + 0.1;
    return true;
  }
  bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override {
    return true;
  }
  bool eval_h(Index, const Number* v, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* r, Index* c, Number* values) override {
    if (values == nullptr) {
      r[0] = c[0] = 0;
    } else {
      values[0] = obj_factor * (12.0 * v[0] * v[0] - 4.0);
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* v, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x.assign(v, v + n);
  }
};

}  // namespace mrpb::teb::testing
