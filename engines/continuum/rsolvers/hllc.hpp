// HLLC approximate Riemann solver (Toro, Spruce & Speares 1994; Toro, "Riemann Solvers and
// Numerical Methods for Fluid Dynamics", 3rd ed., ch. 10, section 10.4), for any EOS through its
// sound speed. Wave speeds: Davis' estimate S_L = min(u_L - c_L, u_R - c_R),
// S_R = max(u_L + c_L, u_R + c_R) (Toro eq. 10.48); contact speed S* (eq. 10.37).
// The star flux is the physical flux of the star state (Toro eq. 10.38-10.39 with
// p* = ½[p_L + p_R + ρ_L(S_L - u_L)(S* - u_L) + ρ_R(S_R - u_R)(S* - u_R)], eq. 10.42 family), so a
// mirrored state (reflective wall) gives S* = 0 and a mass flux of exactly zero.
// Where the star states are not physical (ρ*, p* or e* not positive, or S* outside (S_L, S_R)),
// the face falls back to HLLE.
#pragma once
#include <algorithm>
#include <cmath>

#include "rsolvers/hlle.hpp"
#include "rsolvers/rsolver.hpp"
#include "rsolvers/state.hpp"

namespace granular::euler {

template <class Eos>
inline Flux hllc_flux(const Eos& eos, const FaceState& l, const FaceState& r) {
  const auto tl = eos.thermo(l.rho, l.p), tr = eos.thermo(r.rho, r.p);
  const double cl = std::sqrt(tl.c2), cr = std::sqrt(tr.c2);
  const double sl = std::min(l.un - cl, r.un - cr);
  const double sr = std::max(l.un + cl, r.un + cr);
  const double El = total_energy(l, tl.e);
  if (sl >= 0.0) return physical_flux(l, El);
  const double Er = total_energy(r, tr.e);
  if (sr <= 0.0) return physical_flux(r, Er);
  // Toro eq. 10.37
  const double ml = l.rho * (sl - l.un), mr = r.rho * (sr - r.un);  // mass fluxes through S_L, S_R
  const double ss = (r.p - l.p + l.un * ml - r.un * mr) / (ml - mr);
  const double pstar = 0.5 * (l.p + r.p + ml * (ss - l.un) + mr * (ss - r.un));
  const bool ok = (sl < ss) && (ss < sr) && (pstar > 0.0);
  if (!ok) return hlle_flux(eos, l, r);
  // Star state on the side of the face (Toro eq. 10.39), E* from the energy jump condition.
  const bool left = ss >= 0.0;
  const FaceState& k = left ? l : r;
  const double sk = left ? sl : sr, mk = left ? ml : mr, Ek = left ? El : Er;
  const double rho_s = mk / (sk - ss);
  const double E_s = ((sk - k.un) * Ek - k.p * k.un + pstar * ss) / (sk - ss);
  const double e_s = E_s / rho_s - 0.5 * (ss * ss + k.ut * k.ut);
  if (!(rho_s > 0.0) || !(e_s > 0.0)) return hlle_flux(eos, l, r);
  return {rho_s * ss, rho_s * ss * ss + pstar, rho_s * ss * k.ut, (E_s + pstar) * ss};
}

struct SolverHllc {
  static constexpr bool kShockSensor = false;
  template <class Eos>
  static void prepare(const Eos&, const Grid&, Fields&) {}
  template <class Eos>
  static Flux flux(const Eos& eos, const FaceState& l, const FaceState& r, bool /*transverse_shock*/) {
    return hllc_flux(eos, l, r);
  }
};

static_assert(RiemannSolver<SolverHllc>);

}  // namespace granular::euler
