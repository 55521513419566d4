// MA27's interface (HSL's MA27 specification) on factorBandLdlt. Of MA27's arguments only those
// Ipopt's Ma27TSolverInterface reads are honoured:
//   MA27AD (analyse) reports in INFO(5), INFO(6) the sizes of A and IW that MA27BD needs;
//   MA27BD (factorise) gets the triplet values in A(1..NZ) and leaves the factors in A and IW,
//     with INFO(1) = 0, -3 / -4 (IW / A too small, size needed in INFO(2)) or 3 (singular), and
//     INFO(15) = the number of negative eigenvalues;
//   MA27CD (solve) overwrites RHS with the solution, from A and IW alone.
// Triplets are 1-based, may name either triangle and may repeat (repeats add up), as in MA27.
#include "mrpb/teb/ipopt_band_solver.hpp"

#include <coin/HSLLoader.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>

#include "mrpb/teb/band_ldlt.hpp"

namespace mrpb::teb {

namespace {

// IKEEP carries the pattern's bandwidth from MA27AD to MA27BD, IW the factors' layout from MA27BD
// to MA27CD.
constexpr int kIkeepBandwidth = 0;
constexpr int kIwBandwidth = 0;
constexpr int kIwFactorOffset = 1;
constexpr int kIwHeader = 2;

constexpr int kInfoFlag = 0;
constexpr int kInfoError = 1;
constexpr int kInfoRealsNeeded = 4;
constexpr int kInfoIntegersNeeded = 5;
constexpr int kInfoNegativeEigenvalues = 14;
constexpr int kInfoLength = 20;
constexpr int kFlagIndexOutOfRange = 1;
constexpr int kFlagIntegersTooFew = -3;
constexpr int kFlagRealsTooFew = -4;
constexpr int kFlagSingular = 3;

// The half bandwidth of the pattern, or -1 when an index is outside 1..n.
int halfBandwidth(int n, int nz, const ipfint* irn, const ipfint* icn) {
  int b = 0;
  for (int k = 0; k < nz; ++k) {
    if (irn[k] < 1 || irn[k] > n || icn[k] < 1 || icn[k] > n) return -1;
    b = std::max(b, std::abs(irn[k] - icn[k]));
  }
  return b;
}

// The factors follow the NZ input values in A: MA27BD reads those while it fills the band.
int realsNeeded(int n, int nz, int b) { return nz + n * (b + 1); }

void clear(ipfint* info) { std::fill(info, info + kInfoLength, 0); }

void initialise(ipfint* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  std::fill(cntl, cntl + 5, 0.0);
}

void analyse(ipfint* n, ipfint* nz, const ipfint* irn, const ipfint* icn, ipfint*, ipfint*,
             ipfint* ikeep, ipfint*, ipfint* nsteps, ipfint*, ipfint*, double*, ipfint* info,
             double* ops) {
  clear(info);
  std::fill(ikeep, ikeep + 3 * *n, 0);
  const int b = halfBandwidth(*n, *nz, irn, icn);
  if (b < 0) {
    info[kInfoFlag] = kFlagIndexOutOfRange;
    return;
  }
  ikeep[kIkeepBandwidth] = b;
  *nsteps = 1;
  info[kInfoRealsNeeded] = realsNeeded(*n, *nz, b);
  info[kInfoIntegersNeeded] = kIwHeader;
  *ops = static_cast<double>(*n) * b * b;
}

void factorise(ipfint* n, ipfint* nz, const ipfint* irn, const ipfint* icn, double* a, ipfint* la,
               ipfint* iw, ipfint* liw, ipfint*, ipfint*, ipfint* maxfrt, ipfint*, ipfint*, double*,
               ipfint* info) {
  clear(info);
  *maxfrt = 1;  // MA27CD's workspace W, which the band solve does not use
  const int b = halfBandwidth(*n, *nz, irn, icn);
  if (b < 0) {
    info[kInfoFlag] = kFlagIndexOutOfRange;
    return;
  }
  if (*liw < kIwHeader) {
    info[kInfoFlag] = kFlagIntegersTooFew;
    info[kInfoError] = kIwHeader;
    return;
  }
  if (*la < realsNeeded(*n, *nz, b)) {
    info[kInfoFlag] = kFlagRealsTooFew;
    info[kInfoError] = realsNeeded(*n, *nz, b);
    return;
  }
  double* band = a + *nz;
  std::fill(band, band + *n * (b + 1), 0.0);
  for (int k = 0; k < *nz; ++k) {
    const int r = std::max(irn[k], icn[k]) - 1;
    const int c = std::min(irn[k], icn[k]) - 1;
    band[r * (b + 1) + r - c] += a[k];
  }
  iw[kIwBandwidth] = b;
  iw[kIwFactorOffset] = *nz;
  const BandFactorResult f = factorBandLdlt(*n, b, band);
  info[kInfoFlag] = f.singular ? kFlagSingular : 0;
  info[kInfoNegativeEigenvalues] = f.negative_pivots;
}

void solve(ipfint* n, double* a, ipfint*, ipfint* iw, ipfint*, double*, ipfint*, double* rhs,
           ipfint*, ipfint*, ipfint*, double*) {
  solveBandLdlt(*n, iw[kIwBandwidth], a + iw[kIwFactorOffset], rhs);
}

}  // namespace

void registerIpoptBandSolver() {
  static std::once_flag once;
  std::call_once(once, [] { LSL_setMA27(analyse, factorise, solve, initialise); });
}

}  // namespace mrpb::teb
