// Face states and fluxes of the Riemann solvers, in the frame of the face: un is the velocity
// normal to the face (along the sweep), ut the tangential one.
#pragma once

namespace granular::euler {

struct FaceState {
  double rho, un, ut, p;
};
struct Flux {
  double mass, mom_n, mom_t, energy;
};

// Total energy of a state with internal energy e, and its physical flux (E the total energy).
inline double total_energy(const FaceState& w, double e) { return w.rho * (e + 0.5 * (w.un * w.un + w.ut * w.ut)); }
inline Flux physical_flux(const FaceState& w, double E) {
  return {w.rho * w.un, w.rho * w.un * w.un + w.p, w.rho * w.un * w.ut, (E + w.p) * w.un};
}

}  // namespace granular::euler
