// Kinetic-theory closures of SPEC section 2; see closures.hpp for the formulas.
#include "closures.hpp"

#include <cmath>
#include <numbers>

namespace granular {

double z_henderson(double eta) { return (1.0 + eta * eta / 8.0) / ((1.0 - eta) * (1.0 - eta)); }

double diameter(double eta1) {
  // η1 = n1 π d²/4 and n1 = 1/(√(2π) d g2)  =>  d = 4 √(2π) g2 η1 / π.
  return 4.0 * std::sqrt(2.0 * std::numbers::pi) * g2(eta1) * eta1 / std::numbers::pi;
}

double number_density(double eta1) {
  return 1.0 / (std::sqrt(2.0 * std::numbers::pi) * diameter(eta1) * g2(eta1));
}

double threshold_fraction(double T, double ustar) {
  if (ustar <= 0.0) return 1.0;
  if (T <= 0.0) return 0.0;
  const double s = ustar * ustar / (4.0 * T);
  return std::exp(-s) * (1.0 + s);
}

double cooling_rate(double T, double eta, double eps, double ustar, double d) {
  if (T <= 0.0) return 0.0;
  const double k = 4.0 / (d * std::sqrt(std::numbers::pi)) * (1.0 - eps * eps) * eta * g2(eta);
  return -k * T * std::sqrt(T) * threshold_fraction(T, ustar);
}

double sound_speed_eos(double T, double eta, double eps) {
  const double z = z_granular(eta, eps);
  return std::sqrt(T * (z + eta * dz_granular_deta(eta, eps) + z * z));
}

double sound_speed_paper(double T, double eta) {
  const double a = 1.0 - eta;
  return std::sqrt(T / kT1 * (1.0 + 1.0 / (a * a) + 2.0 * eta / a));
}

}  // namespace granular
