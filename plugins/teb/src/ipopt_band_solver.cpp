// MA27's interface (HSL's MA27 specification) on factorBandLdlt. Of MA27's arguments only those
// Ipopt's Ma27TSolverInterface reads are honoured:
//   MA27AD (analyse) reports in INFO(5), INFO(6) the sizes of A and IW that MA27BD needs;
//   MA27BD (factorise) gets the triplet values in A(1..NZ) and leaves the factors in A and IW,
//     with INFO(1) = 0, -3 / -4 (IW / A too small, size needed in INFO(2)) or 3 (singular), and
//     INFO(15) = the number of negative eigenvalues;
//   MA27CD (solve) overwrites RHS with the solution, from A and IW alone.
// Triplets are 1-based, may name either triangle and may repeat (repeats add up), as in MA27.
// MA27AD checks their range; MA27BD takes the pattern MA27AD saw, as Ipopt passes it unchanged.
#include "mrpb/teb/ipopt_band_solver.hpp"

#include <coin/HSLLoader.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>

#include "mrpb/teb/band_ldlt.hpp"

namespace mrpb::teb {

namespace {

// IKEEP carries the pattern's bandwidth from MA27AD to MA27BD, and whether IW holds the band slot
// of every triplet yet; IW holds the factors' layout for MA27CD, then those slots. Ipopt keeps
// both arrays between factorisations of one structure; it replaces IW only after MA27BD asks for
// more room, which clears the flag.
enum IkeepEntry : int { kIkeepBandwidth = 0, kIkeepSlotsReady = 1 };
enum IwEntry : int { kIwBandwidth = 0, kIwFactorOffset = 1, kIwHeader = 2 };
// MA27's INFO array (0-based here) and the values of its INFO(1), IFLAG.
enum InfoEntry : int {
  kInfoFlag = 0,
  kInfoError = 1,
  kInfoRealsNeeded = 4,
  kInfoIntegersNeeded = 5,
  kInfoNegativeEigenvalues = 14,
  kInfoLength = 20
};
enum Flag : int {
  kFlagIndexOutOfRange = 1,
  kFlagSingular = 3,
  kFlagIntegersTooFew = -3,
  kFlagRealsTooFew = -4
};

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
int integersNeeded(int nz) { return kIwHeader + nz; }

// Where triplet k adds into the band (row-major lower band, half bandwidth b).
void computeSlots(int nz, int b, const ipfint* irn, const ipfint* icn, ipfint* slots) {
  for (int k = 0; k < nz; ++k) {
    const int r = std::max(irn[k], icn[k]) - 1;
    const int c = std::min(irn[k], icn[k]) - 1;
    slots[k] = r * (b + 1) + r - c;
  }
}

// Asks Ipopt for larger workspaces (it reallocates IW, so the slots must be made again).
void needMore(int flag, int size, ipfint* ikeep, ipfint* info) {
  info[kInfoFlag] = flag;
  info[kInfoError] = size;
  ikeep[kIkeepSlotsReady] = 0;
}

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
  info[kInfoIntegersNeeded] = integersNeeded(*nz);
  *ops = static_cast<double>(*n) * b * b;
}

void factorise(ipfint* n, ipfint* nz, const ipfint* irn, const ipfint* icn, double* a, ipfint* la,
               ipfint* iw, ipfint* liw, ipfint* ikeep, ipfint*, ipfint* maxfrt, ipfint*, ipfint*,
               double*, ipfint* info) {
  clear(info);
  *maxfrt = 1;  // MA27CD's workspace W, which the band solve does not use
  const int b = ikeep[kIkeepBandwidth];
  if (*liw < integersNeeded(*nz)) {
    needMore(kFlagIntegersTooFew, integersNeeded(*nz), ikeep, info);
    return;
  }
  if (*la < realsNeeded(*n, *nz, b)) {
    needMore(kFlagRealsTooFew, realsNeeded(*n, *nz, b), ikeep, info);
    return;
  }
  ipfint* const slots = iw + kIwHeader;
  if (ikeep[kIkeepSlotsReady] == 0) {
    computeSlots(*nz, b, irn, icn, slots);
    ikeep[kIkeepSlotsReady] = 1;
  }
  double* band = a + *nz;
  std::fill(band, band + *n * (b + 1), 0.0);
  for (int k = 0; k < *nz; ++k) band[slots[k]] += a[k];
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
