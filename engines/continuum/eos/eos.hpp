// What the solver needs of an equation of state (eos/granular.hpp, eos/ideal.hpp): p(ρ, e), e(ρ, p),
// c²(ρ, p), e and c² together for the Riemann solvers, the temperature of a state, and whether a
// density is physical. A new EOS: a struct with these, a name in choices.hpp, a case in
// Simulation's dispatch.
#pragma once
#include <concepts>

namespace granular::euler {

template <class E>
concept EquationOfState = requires(const E eos, double rho, double p, double e) {
  { eos.pressure(rho, e) } -> std::same_as<double>;
  { eos.internal_energy(rho, p) } -> std::same_as<double>;
  { eos.sound_speed2(rho, p) } -> std::same_as<double>;
  { eos.thermo(rho, p).e } -> std::convertible_to<double>;
  { eos.thermo(rho, p).c2 } -> std::convertible_to<double>;
  { eos.temperature(rho, p) } -> std::same_as<double>;
  { eos.admissible(rho) } -> std::same_as<bool>;
};

}  // namespace granular::euler
