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

// Physical flux and total energy of a state, with e from the EOS.
template <class Eos>
inline double total_energy(const Eos& eos, const FaceState& w) {
  return w.rho * (eos.internal_energy(w.rho, w.p) + 0.5 * (w.un * w.un + w.ut * w.ut));
}

}  // namespace granular::euler
