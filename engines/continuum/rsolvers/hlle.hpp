// HLLE approximate Riemann solver: Harten, Lax & van Leer (1983) with Einfeldt's (1988) wave-speed
// estimates, S_L = min(u_L - c_L, ū - d̄), S_R = max(u_R + c_R, ū + d̄), where ū is the Roe average
// and d̄² = (√ρ_L c_L² + √ρ_R c_R²)/(√ρ_L + √ρ_R) + ½ √ρ_L √ρ_R/(√ρ_L + √ρ_R)² (u_R - u_L)²
// (an estimate that needs no particular EOS). Toro, "Riemann Solvers...", 3rd ed., section 10.3.
// Positivity preserving; the fallback of HLLC.
#pragma once
#include <algorithm>
#include <cmath>

#include "grid.hpp"
#include "rsolvers/rsolver.hpp"
#include "rsolvers/state.hpp"

namespace granular::euler {

template <class Eos>
inline Flux hlle_flux(const Eos& eos, const FaceState& l, const FaceState& r) {
  const auto tl = eos.thermo(l.rho, l.p), tr = eos.thermo(r.rho, r.p);
  const double cl2 = tl.c2, cr2 = tr.c2;
  const double sql = std::sqrt(l.rho), sqr = std::sqrt(r.rho), isum = 1.0 / (sql + sqr);
  const double u_roe = (sql * l.un + sqr * r.un) * isum;
  const double du = r.un - l.un;
  const double d2 = (sql * cl2 + sqr * cr2) * isum + 0.5 * sql * sqr * isum * isum * du * du;
  const double d = std::sqrt(d2);
  const double sl = std::min(l.un - std::sqrt(cl2), u_roe - d);
  const double sr = std::max(r.un + std::sqrt(cr2), u_roe + d);
  const double El = total_energy(l, tl.e), Er = total_energy(r, tr.e);
  const Flux fl = physical_flux(l, El);
  if (sl >= 0.0) return fl;
  const Flux fr = physical_flux(r, Er);
  if (sr <= 0.0) return fr;
  // F = (S_R F_L - S_L F_R + S_L S_R (U_R - U_L)) / (S_R - S_L)   (Toro eq. 10.21)
  const double inv = 1.0 / (sr - sl), slsr = sl * sr;
  return {(sr * fl.mass - sl * fr.mass + slsr * (r.rho - l.rho)) * inv,
          (sr * fl.mom_n - sl * fr.mom_n + slsr * (r.rho * r.un - l.rho * l.un)) * inv,
          (sr * fl.mom_t - sl * fr.mom_t + slsr * (r.rho * r.ut - l.rho * l.ut)) * inv,
          (sr * fl.energy - sl * fr.energy + slsr * (Er - El)) * inv};
}

struct SolverHlle {
  static constexpr bool kShockSensor = false;
  template <class Eos>
  static void prepare(const Eos&, const Grid&, Fields&) {}
  template <class Eos>
  static Flux flux(const Eos& eos, const FaceState& l, const FaceState& r, bool /*transverse_shock*/) {
    return hlle_flux(eos, l, r);
  }
};

static_assert(RiemannSolver<SolverHlle>);

}  // namespace granular::euler
