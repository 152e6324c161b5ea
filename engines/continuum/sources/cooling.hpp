// Collisional cooling of the granular gas, the source of the energy equation (SPEC section 2):
// dT/dt = ζ*/ρ = -K(η) T^{3/2} F(T),  K = (4/(d√π)) (1 - ε²) η g2(η)  (Brilliantov & Pöschel),
// F = e^{-s}(1 + s), s = u*²/(4T) (the impact-velocity threshold; F = 1 for u* = 0).
// Applied per cell at fixed ρ and velocity (Strang splitting), energy removed from E only.
// * u* = 0: exact, T_new = T / (1 + ½ K √T Δt)²  (Haff's law).
// * u* > 0: integrated in w = T^{-1/2}, for which dw/dt = ½ K F is bounded (0 ≤ F ≤ 1) and w can
//   only grow, so T = 1/w² stays positive for any step; classical RK4, subcycled so that
//   K √T (F + s² e^{-s}) h ≤ 1/4 (the stiffness |∂(dw/dt)/∂w| is K s² e^{-s} √T).
// * --eta-elastic: no cooling where η > η_elastic (Kamenetsky et al. 2000); 0 disables the cut-off.
#pragma once
#include <cmath>
#include <numbers>

#include "closures.hpp"

namespace granular::euler {

struct Cooling {
  bool on = false;
  double eta1 = 0.012, eps = 0.95, ustar = 10.0, d = 0.039, eta_elastic = 0.0;

  double coefficient(double rho) const {
    const double eta = eta1 * rho;
    if (eta_elastic > 0.0 && eta > eta_elastic) return 0.0;
    return 4.0 / (d * std::sqrt(std::numbers::pi)) * (1.0 - eps * eps) * eta * granular::g2(eta);
  }

  // Temperature after a time dt of cooling at density rho.
  double cool(double T, double rho, double dt) const {
    const double k = coefficient(rho);
    if (!(k > 0.0) || !(T > 0.0)) return T;
    const double sqrtT = std::sqrt(T);
    if (ustar <= 0.0) {
      const double a = 1.0 + 0.5 * k * sqrtT * dt;
      return T / (a * a);
    }
    const double u2 = ustar * ustar;
    // s > 40: F < 2e-16, so the relative change K √T F Δt is below round-off (cold upstream gas), for
    // a step (K √T Δt < 1) or any time whose bound by F(s) is below it (the inflow's gas, cooled
    // over the whole run in one call: through the loop below, 1/w² gave back 0.5000000000000001).
    if (u2 > 160.0 * T) {
      const double s = 0.25 * u2 / T;
      if (k * sqrtT * dt < 1.0 || k * sqrtT * std::exp(-s) * (1.0 + s) * dt < 0x1p-53) return T;
    }
    auto f = [&](double w) {
      const double s = 0.25 * u2 * w * w;
      return 0.5 * k * std::exp(-s) * (1.0 + s);
    };
    // Substeps h ≤ 1/(4 r), r = K √T (F + s² e^{-s}) bounding both the relative growth of w and
    // the stiffness; r collapses once the gas is below the threshold, so huge dt stay cheap.
    double w = 1.0 / sqrtT, remaining = dt;
    for (int m = 0; m < 100000 && remaining > 0.0; ++m) {
      const double s = 0.25 * u2 * w * w;
      if (s > 60.0) break;
      const double es = std::exp(-s), r = k / w * (es * (1.0 + s) + s * s * es);
      const double h = std::min(remaining, 0.25 / r);
      const double k1 = 0.5 * k * es * (1.0 + s), k2 = f(w + 0.5 * h * k1), k3 = f(w + 0.5 * h * k2), k4 = f(w + h * k3);
      w += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      remaining -= h;
    }
    return 1.0 / (w * w);
  }
};

}  // namespace granular::euler
