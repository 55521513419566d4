// Ipopt with the band solver registered as MA27, against Ipopt with MUMPS, on small NLPs whose
// KKT matrices are indefinite (an equality constraint) or need inertia correction (a non-convex
// objective): the two solvers must agree on the optimum.
#include "mrpb/teb/ipopt_band_solver.hpp"

#include <gtest/gtest.h>
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>

#include <sstream>
#include <string>
#include <vector>

namespace mrpb::teb {
namespace {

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

template <class Nlp>
std::vector<double> solveWith(const std::string& linear_solver) {
  registerIpoptBandSolver();
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("linear_solver", linear_solver);
  app->Options()->SetStringValue("linear_system_scaling", "none");
  std::istringstream no_option_file;
  EXPECT_EQ(app->Initialize(no_option_file), Ipopt::Solve_Succeeded);
  Ipopt::SmartPtr<Nlp> nlp = new Nlp();
  EXPECT_EQ(app->OptimizeTNLP(nlp), Ipopt::Solve_Succeeded) << linear_solver;
  return nlp->x;
}

TEST(IpoptBandSolver, SolvesAnEqualityConstrainedProblemAsMumpsDoes) {
  const std::vector<double> band = solveWith<ConstrainedSphere>("ma27");
  const std::vector<double> mumps = solveWith<ConstrainedSphere>("mumps");
  ASSERT_EQ(band.size(), 4u);
  // The optimum is x_i = i - 5/4 (the multiplier spreads the excess sum 6 - 1 evenly).
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(band[i], i - 1.25, 1e-6);
    EXPECT_NEAR(band[i], mumps[i], 1e-8);
  }
}

TEST(IpoptBandSolver, CorrectsTheInertiaOfANonConvexProblemAsMumpsDoes) {
  const std::vector<double> band = solveWith<DoubleWell>("ma27");
  const std::vector<double> mumps = solveWith<DoubleWell>("mumps");
  ASSERT_EQ(band.size(), 1u);
  EXPECT_NEAR(4.0 * band[0] * (band[0] * band[0] - 1.0) + 0.1, 0.0, 1e-6);
  EXPECT_GT(12.0 * band[0] * band[0] - 4.0, 0.0);  // a minimum, not the maximum near 0
  EXPECT_NEAR(band[0], mumps[0], 1e-8);
}

}  // namespace
}  // namespace mrpb::teb
