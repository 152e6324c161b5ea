// Granular equation of state of smooth inelastic hard disks (SPEC section 2; Sirmas & Radulescu,
// after Brilliantov & Pöschel): p = ρ T Z(η), Z = 1 + (1+ε) η g2(η), e = T (2D, m = 1), and the
// thermodynamically consistent sound speed c² = (∂p/∂ρ)_e + (p/ρ²)(∂p/∂e)_ρ = T [Z + η Z' + Z²].
// Code units: ρ1 = 1, so the local packing fraction is η = η1 ρ.
#pragma once
#include <cmath>

namespace granular::euler {

struct GranularEos {
  double eta1 = 0.012;  // packing fraction of ρ = 1
  double eps = 0.95;    // restitution in Z (ε = 1: Henderson's elastic EOS)

  // Z(η) and η Z'(η)/Z, with g2 = (1 - 7η/16)/(1 - η)² (Torquato).
  struct Compressibility { double z, eta_dz_over_z; };
  Compressibility compressibility(double rho) const {
    const double eta = eta1 * rho, a = 1.0 - eta, ia = 1.0 / a;
    const double eta_g2 = eta * (1.0 - 7.0 / 16.0 * eta) * ia * ia;
    const double d_eta_g2 = ((1.0 - 7.0 / 8.0 * eta) * a + 2.0 * eta * (1.0 - 7.0 / 16.0 * eta)) * ia * ia * ia;
    const double z = 1.0 + (1.0 + eps) * eta_g2;
    return {z, eta * (1.0 + eps) * d_eta_g2 / z};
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
  double temperature(double /*rho*/, double e) const { return e; }
  // The EOS diverges at η = 1; hexagonal close packing bounds physical states.
  bool admissible(double rho) const { return eta1 * rho < 0.9069; }
};

}  // namespace granular::euler
