// LDL^T factorisation of a symmetric banded matrix, without pivoting, with its inertia.
//
// The band problem's damped Gauss-Newton matrix (plus Ipopt's barrier diagonal) is positive
// definite and banded with half bandwidth 10, so a pivot-free band factorisation is stable for it
// and costs O(n b^2): microseconds where a general sparse solver spends milliseconds on setup.
// An indefinite matrix still factors when no pivot vanishes, and the count of negative pivots is
// then its number of negative eigenvalues (Sylvester's law of inertia).
//
// Storage: the lower band row by row, entry (r, c), r - b <= c <= r, at r * (b + 1) + r - c
// (the diagonal first), the layout of Problem::evaluate's Hessian.
#pragma once

namespace mrpb::teb {

struct BandFactorResult {
  bool singular = false;    // a pivot vanished (relative to the matrix' largest entry)
  int negative_pivots = 0;  // pivots < 0 before the factorisation stopped
};

// Overwrites `band` (n rows, half bandwidth b) with D on the diagonal and the unit lower factor
// L below it; stops at the first vanishing pivot. Not thread-affine: touches only its arguments.
BandFactorResult factorBandLdlt(int n, int b, double* band);

// Solves (L D L^T) x = rhs in place, with `factors` from a factorBandLdlt that was not singular.
void solveBandLdlt(int n, int b, const double* factors, double* rhs);

// The sweeps of solveBandLdlt on their own: L x = rhs and L^T x = rhs, in place (L unit lower).
void solveBandLower(int n, int b, const double* factors, double* rhs);
void solveBandLowerTransposed(int n, int b, const double* factors, double* rhs);

}  // namespace mrpb::teb
