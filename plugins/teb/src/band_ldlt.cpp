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
  // Row r's entry in column c is row(r)[-c]: rows are stored diagonal first, columns descending.
  // Entries outside the matrix (row r < b has only r + 1) are never read: every loop starts at
  // max(0, r - b).
  auto row = [band, stride](int r) { return band + r * stride + r; };
  const double tiny = 64.0 * std::numeric_limits<double>::epsilon() * largestMagnitude(n, b, band);
  BandFactorResult result;
  for (int r = 0; r < n; ++r) {
    double* const lr = row(r);
    const int first = std::max(0, r - b);
    // Row r of L D: u_c = A_rc - sum_{k<c} u_k L_ck, then L_rc = u_c / d_c. The u_k are kept
    // in L's slots until the row is done, so no scratch is needed.
    for (int c = first; c < r; ++c) {
      const double* const lc = row(c);
      double u = lr[-c];
      for (int k = std::max(first, c - b); k < c; ++k) u -= lr[-k] * lc[-k];
      lr[-c] = u;
    }
    double d = lr[-r];
    for (int c = first; c < r; ++c) {
      const double u = lr[-c];
      lr[-c] = u / row(c)[-c];
      d -= u * lr[-c];
    }
    if (!(std::abs(d) > tiny)) {
      result.singular = true;
      return result;
    }
    lr[-r] = d;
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
