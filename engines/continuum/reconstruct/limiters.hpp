// Slope limiters for piecewise-linear (MUSCL) reconstruction: given the backward and forward
// differences a = W_i - W_{i-1}, b = W_{i+1} - W_i, return the limited slope Δ_i (per cell).
// Toro, "Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed., section 13.4 / 14.2;
// van Leer (1977), MC: van Leer (1977) monotonised central. "none" gives first-order Godunov;
// "central" is the unlimited Fromm slope (a + b)/2, for smooth problems and order-of-accuracy checks.
// A new limiter: a struct with slope(a, b), a name in choices.hpp, a case in Simulation's dispatch.
#pragma once
#include <algorithm>
#include <cmath>
#include <concepts>

namespace granular::euler {

template <class L>
concept SlopeLimiter = requires(double a, double b) {
  { L::slope(a, b) } -> std::same_as<double>;
};

struct LimiterNone {
  static double slope(double, double) { return 0.0; }
};
struct LimiterCentral {
  static double slope(double a, double b) { return 0.5 * (a + b); }
};
struct LimiterMinmod {
  static double slope(double a, double b) {
    if (a * b <= 0.0) return 0.0;
    return std::fabs(a) < std::fabs(b) ? a : b;
  }
};
struct LimiterVanLeer {
  static double slope(double a, double b) {
    const double ab = a * b;
    return ab > 0.0 ? 2.0 * ab / (a + b) : 0.0;
  }
};
struct LimiterMC {
  static double slope(double a, double b) {
    if (a * b <= 0.0) return 0.0;
    const double s = a > 0.0 ? 1.0 : -1.0;
    return s * std::min({2.0 * std::fabs(a), 2.0 * std::fabs(b), 0.5 * std::fabs(a + b)});
  }
};
struct LimiterSuperbee {
  static double slope(double a, double b) {
    if (a * b <= 0.0) return 0.0;
    const double s = a > 0.0 ? 1.0 : -1.0, fa = std::fabs(a), fb = std::fabs(b);
    return s * std::max(std::min(2.0 * fa, fb), std::min(fa, 2.0 * fb));
  }
};

}  // namespace granular::euler
