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
  // Entries outside the matrix (row r < b has only r + 1) are never read.
  auto row = [band, stride](int r) { return band + r * stride + r; };
  const double tiny = 64.0 * std::numeric_limits<double>::epsilon() * largestMagnitude(n, b, band);
  BandFactorResult result;
  // Right-looking: column k's pivot scales its column into L and updates the rows below it,
  // A_rj -= A_rk L_jk for k < j <= r <= k + b. Each entry receives its updates in ascending k,
  // the order of the dot products of a row-by-row factorisation, so the factors are the same to
  // the bit; but the updates of one column are independent of each other, where a row's dot
  // products are one chain of dependent subtractions (profiled: that chain bounded the time).
  for (int k = 0; k < n; ++k) {
    const double d = row(k)[-k];
    if (!(std::abs(d) > tiny)) {
      result.singular = true;
      return result;
    }
    if (d < 0.0) ++result.negative_pivots;
    const int last = std::min(n - 1, k + b);
    for (int r = k + 1; r <= last; ++r) {
      double* const lr = row(r);
      const double u = lr[-k];
      lr[-k] = u / d;
      for (int j = k + 1; j <= r; ++j) lr[-j] -= u * row(j)[-k];
    }
  }
  return result;
}

void solveBandLower(int n, int b, const double* factors, double* rhs) {
  const int stride = b + 1;
  for (int r = 0; r < n; ++r) {
    const double* const lr = factors + r * stride + r;  // lr[-c]: L(r, c)
    for (int c = std::max(0, r - b); c < r; ++c) rhs[r] -= lr[-c] * rhs[c];
  }
}

void solveBandLowerTransposed(int n, int b, const double* factors, double* rhs) {
  const int stride = b + 1;
  for (int r = n - 1; r >= 0; --r) {
    const double* const lr = factors + r * stride + r;
    for (int c = std::max(0, r - b); c < r; ++c) rhs[c] -= lr[-c] * rhs[r];
  }
}

void solveBandLdlt(int n, int b, const double* factors, double* rhs) {
  const int stride = b + 1;
  solveBandLower(n, b, factors, rhs);
  for (int r = 0; r < n; ++r) rhs[r] /= factors[r * stride];
  solveBandLowerTransposed(n, b, factors, rhs);
}

}  // namespace mrpb::teb
