// The transport coefficients the Navier–Stokes model uses (SPEC section 10): Enskog's for smooth
// elastic hard disks (engines/common/closures.hpp, enskog_transport) at the local temperature and
// packing fraction η = η1 ρ, or constants (verification: analytic decay rates, and zero
// coefficients, which must reproduce the Euler model bit for bit).
#pragma once
#include "closures.hpp"

namespace granular::euler {

struct TransportModel {
  bool enskog = true;
  double eta1 = 0.012;                 // packing fraction of ρ = 1 (Enskog)
  Transport constant{0.0, 0.0, 0.0};   // μ, μ_b, κ when not Enskog
  Transport at(double rho, double T) const {
    return enskog ? enskog_transport(T > 0.0 ? T : 0.0, eta1 * rho, eta1) : constant;
  }
};

}  // namespace granular::euler
