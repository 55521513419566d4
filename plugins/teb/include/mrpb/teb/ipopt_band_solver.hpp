// factorBandLdlt as Ipopt's linear solver.
//
// Debian's Ipopt 3.11 is built with MUMPS only, whose per-factorisation setup dominates a band
// problem of ~100 variables (docs/planners/teb.md). Ipopt 3.11 has no public hook for another
// solver, but it calls HSL's MA27 through function pointers that LSL_setMA27 (HSLLoader.h) sets.
// Registering the band factorisation under MA27's Fortran interface makes Ipopt's
// `linear_solver ma27` run it, with Ipopt's own inertia correction on top.
#pragma once

namespace mrpb::teb {

// Points Ipopt's MA27 entries at the band solver. Idempotent and thread-safe; afterwards
// `linear_solver ma27` means this solver for every Ipopt application in the process.
void registerIpoptBandSolver();

}  // namespace mrpb::teb
