// What a Riemann solver offers the MUSCL-Hancock step (muscl_hancock.hpp): the flux through a face
// from its left and right states (in the face's frame, rsolvers/state.hpp), for any EOS; and, for a
// solver that switches on a shock sensor, a pass before the fluxes of a step (kShockSensor, prepare)
// and whether a face runs across a strong shock. One solver per file: rsolvers/hllc.hpp,
// rsolvers/hlle.hpp, rsolvers/hybrid.hpp. A new solver: a file with such a struct, a name in
// choices.hpp, a case in Simulation's dispatch (simulation.cpp).
#pragma once
#include <concepts>

#include "eos/granular.hpp"
#include "grid.hpp"
#include "rsolvers/state.hpp"

namespace granular::euler {

template <class S, class Eos = GranularEos>
concept RiemannSolver = requires(const Eos eos, const Grid g, Fields f, const FaceState l, const FaceState r, bool shock) {
  { S::kShockSensor } -> std::convertible_to<bool>;
  S::prepare(eos, g, f);
  { S::flux(eos, l, r, shock) } -> std::same_as<Flux>;
};

}  // namespace granular::euler
