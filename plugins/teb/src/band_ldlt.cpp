#include "mrpb/teb/band_ldlt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrpb::teb {

namespace {

double largestMagnitude(int n, int b, const double* band) {
  double m = 0.0;
  for (int i = 0; i < n * (b + 1); ++i) m = std::max(m, std::abs(band[i]));
  return m;
}

}  // namespace

BandFactorResult factorBandLdlt(int n, int b, double* band) {
  const int stride = b + 1;
  auto at = [&](int r, int c) -> double& { return band[r * stride + r - c]; };
  // Entries outside the matrix (row r < b has only r + 1) are never read: every loop starts at
  // max(0, r - b).
  const double tiny = 64.0 * std::numeric_limits<double>::epsilon() * largestMagnitude(n, b, band);
  BandFactorResult result;
  for (int r = 0; r < n; ++r) {
    const int first = std::max(0, r - b);
    // Row r of L D: u_c = A_rc - sum_{k<c} u_k L_ck, then L_rc = u_c / d_c. The u_k are kept
    // in L's slots until the row is done, so no scratch is needed.
    double d = at(r, r);
    for (int c = first; c < r; ++c) {
      double u = at(r, c);
      for (int k = std::max(first, c - b); k < c; ++k) u -= at(r, k) * at(c, k);
      at(r, c) = u;
    }
    for (int c = first; c < r; ++c) {
      const double u = at(r, c);
      at(r, c) = u / at(c, c);
      d -= u * at(r, c);
    }
    if (!(std::abs(d) > tiny)) {
      result.singular = true;
      return result;
    }
    at(r, r) = d;
    if (d < 0.0) ++result.negative_pivots;
  }
  return result;
}

void solveBandLdlt(int n, int b, const double* factors, double* rhs) {
  const int stride = b + 1;
  auto at = [&](int r, int c) { return factors[r * stride + r - c]; };
  for (int r = 0; r < n; ++r) {
    for (int c = std::max(0, r - b); c < r; ++c) rhs[r] -= at(r, c) * rhs[c];
  }
  for (int r = 0; r < n; ++r) rhs[r] /= at(r, r);
  for (int r = n - 1; r >= 0; --r) {
    for (int c = std::max(0, r - b); c < r; ++c) rhs[c] -= at(r, c) * rhs[r];
  }
}

}  // namespace mrpb::teb
