// Kinetic-theory closures of a gas of smooth hard disks (SPEC section 2).
//
// Code units everywhere: lengths in λ1 (initial mean free path), speeds in u_rms1, mass m = 1,
// so the initial temperature T1 = ½ m u_rms1² = 1/2 and T/T1 = 2 T. Packing fraction η = n π d²/4.
#pragma once
#include <cmath>

namespace granular {

inline constexpr double kT1 = 0.5;               // T1 in code units (m = u_rms1 = 1)
inline constexpr double kCloseHexPacking = 0.9069;  // η of hexagonal close packing; valid η < this

// Pair correlation at contact, Torquato (1995): g2 = (1 - 7η/16) / (1 - η)². (Inline, with Z and
// dZ/dη below: the continuum engine's EOS and cooling evaluate them in their inner loops.)
inline double g2(double eta) { return (1.0 - 7.0 * eta / 16.0) / ((1.0 - eta) * (1.0 - eta)); }

// Henderson's hard-disk compressibility Z_H = (1 + η²/8) / (1 - η)² = 1 + 2 η g2(η).
double z_henderson(double eta);

// Granular compressibility Z = 1 + (1 + ε) η g2(η), and dZ/dη.
inline double z_granular(double eta, double eps) { return 1.0 + (1.0 + eps) * eta * g2(eta); }
inline double dz_granular_deta(double eta, double eps) {
  // d/dη [η g2] = [(1 - 7η/8)(1 - η) + 2η(1 - 7η/16)] / (1 - η)³
  const double a = 1.0 - eta;
  const double d_eta_g2 = ((1.0 - 7.0 * eta / 8.0) * a + 2.0 * eta * (1.0 - 7.0 * eta / 16.0)) / (a * a * a);
  return (1.0 + eps) * d_eta_g2;
}

// Disk diameter d/λ1 and number density n1 λ1² fixed by η1 through λ1 = 1/(√(2π) d g2(η1) n1).
double diameter(double eta1);
double number_density(double eta1);

// Fraction of the energy dissipation carried by collisions with g_n > u*, for a 2D Maxwellian at
// temperature T: F = e^{-s}(1 + s), s = u*²/(4T) (= u*²/(2 u_rms²)).
double threshold_fraction(double T, double ustar);

// dT/dt = ζ*/ρ of the threshold-corrected cooling of Brilliantov & Pöschel:
// ζ*/ρ = -(4/(d√π)) (1 - ε²) T^{3/2} η g2(η) F(T, u*). Negative or zero.
double cooling_rate(double T, double eta, double eps, double ustar, double d);

// Sound speed consistent with p = ρ T Z(η, ε) and e = T: c² = T [Z + η Z'(η) + Z²].
double sound_speed_eos(double T, double eta, double eps);

// Sound speed as printed in the paper (Sirmas et al. 2012):
// c/u_rms1 = sqrt( (T/T1) (1 + (1-η)^-2 + 2η (1-η)^-1) ).
double sound_speed_paper(double T, double eta);

// Enskog transport coefficients of smooth elastic hard disks (SPEC section 10): Gass (1971),
// J. Chem. Phys. 54, 1898; Garzó & Dufty (1999), Phys. Rev. E 59, 5895, at d = 2, α = 1, in the
// first Sonine approximation, with χ = g2(η):
//   μ = μ0 [1/χ + 2η + (1 + 8/π) η² χ],  μ_b = (16/π) μ0 η² χ,  κ = κ0 [1/χ + 3η + (9/4 + 4/π) η² χ],
//   μ0 = (1/(2d)) √(mT/π),  κ0 = (2/d) √(T/(πm)) = 4 μ0/m  (the dilute Chapman–Enskog values).
// In code units (λ1, u_rms1, m = 1, ρ1 = m n1, T in m u_rms1²) a viscosity is divided by m n1 λ1 u_rms1
// and a conductivity by n1 λ1 u_rms1, so μ0 = √(T/π) / (2 d n1) with d, n1 of η1, and
// 1/(d n1) = √(2π) g2(η1) by the definition of λ1.
struct Transport {
  double shear, bulk, conductivity;  // μ, μ_b, κ
};
inline Transport enskog_transport(double T, double eta, double eta1) {
  constexpr double pi = 3.14159265358979323846;
  const double mu0 = 0.5 * 2.50662827463100050242 * g2(eta1) * std::sqrt(T / pi);  // √(2π) g2(η1) √(T/π) / 2
  const double chi = g2(eta), e2chi = eta * eta * chi;
  return {mu0 * (1.0 / chi + 2.0 * eta + (1.0 + 8.0 / pi) * e2chi), mu0 * (16.0 / pi) * e2chi,
          4.0 * mu0 * (1.0 / chi + 3.0 * eta + (9.0 / 4.0 + 4.0 / pi) * e2chi)};
}

}  // namespace granular
