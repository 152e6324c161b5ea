// Granular equation of state of smooth inelastic hard disks (SPEC section 2; Sirmas & Radulescu,
// after Brilliantov & Pöschel): p = ρ T Z(η), Z = 1 + (1+ε) η g2(η), e = T (2D, m = 1), and the
// thermodynamically consistent sound speed c² = (∂p/∂ρ)_e + (p/ρ²)(∂p/∂e)_ρ = T [Z + η Z' + Z²].
// Code units: ρ1 = 1, so the local packing fraction is η = η1 ρ.
#pragma once
#include <cmath>

#include "closures.hpp"
#include "eos/eos.hpp"

namespace granular::euler {

struct GranularEos {
  double eta1 = 0.012;  // packing fraction of ρ = 1
  double eps = 0.95;    // restitution in Z (ε = 1: Henderson's elastic EOS)

  // Z(η) and η Z'(η)/Z (the closures of SPEC section 2).
  struct Compressibility { double z, eta_dz_over_z; };
  Compressibility compressibility(double rho) const {
    const double eta = eta1 * rho, z = granular::z_granular(eta, eps);
    return {z, eta * granular::dz_granular_deta(eta, eps) / z};
  }
  double pressure(double rho, double e) const { return rho * e * compressibility(rho).z; }
  double internal_energy(double rho, double p) const { return p / (rho * compressibility(rho).z); }
  // c² from (ρ, p): c² = (p/ρ)(1 + Z + η Z'/Z).
  double sound_speed2(double rho, double p) const {
    const auto c = compressibility(rho);
    return p / rho * (1.0 + c.z + c.eta_dz_over_z);
  }
  // e and c² together (one evaluation of Z), for the Riemann solvers.
  struct Thermo { double e, c2; };
  Thermo thermo(double rho, double p) const {
    const auto c = compressibility(rho);
    const double p_over_rho = p / rho;
    return {p_over_rho / c.z, p_over_rho * (1.0 + c.z + c.eta_dz_over_z)};
  }
  double temperature(double rho, double p) const { return internal_energy(rho, p); }  // e = T
  // The EOS diverges at η = 1; hexagonal close packing bounds physical states.
  bool admissible(double rho) const { return eta1 * rho < granular::kCloseHexPacking; }
};

static_assert(EquationOfState<GranularEos>);

}  // namespace granular::euler
