// Ideal-gas equation of state p = (γ - 1) ρ e, c² = γ p / ρ, for verification against exact
// Riemann solutions (Toro, "Riemann Solvers and Numerical Methods for Fluid Dynamics", ch. 4).
// Its "temperature" is p/ρ (energy units, m = 1).
#pragma once
#include "eos/eos.hpp"

namespace granular::euler {

struct IdealEos {
  double gamma = 1.4;
  double pressure(double rho, double e) const { return (gamma - 1.0) * rho * e; }
  double internal_energy(double rho, double p) const { return p / ((gamma - 1.0) * rho); }
  double sound_speed2(double rho, double p) const { return gamma * p / rho; }
  struct Thermo { double e, c2; };
  Thermo thermo(double rho, double p) const { return {p / ((gamma - 1.0) * rho), gamma * p / rho}; }
  double temperature(double rho, double p) const { return p / rho; }
  bool admissible(double) const { return true; }
};

static_assert(EquationOfState<IdealEos>);

}  // namespace granular::euler
