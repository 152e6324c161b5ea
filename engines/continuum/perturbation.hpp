// Density perturbations of the 2D piston problem (SPEC section 4; Sirmas & Radulescu, "random
// density perturbations ... in cells with area 0.5 λ × 0.5 λ"): δ is piecewise constant on square
// cells of side `cell` fixed in the gas, Gaussian with standard deviation σ, clipped at ±3σ.
// Cell (a, b) covers ξ ∈ [a h, (a+1) h), y ∈ [b h, (b+1) h), with ξ the gas coordinate
// (ξ = x + u_p t for the unshocked gas moving at -u_p in the piston frame).
// δ(a, b) is a counter-based deviate (SplitMix64 of seed, a, b; Box-Muller), so any cell of an
// unbounded inflow can be drawn in any order and every platform gives the same field.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace granular::euler {

class Perturbation {
 public:
  Perturbation(double sigma, double cell, std::uint64_t seed) : sigma_(sigma), cell_(cell), seed_(seed) {}

  double delta(long a, long b) const {
    if (sigma_ <= 0.0) return 0.0;
    const std::uint64_t h1 = mix(seed_ ^ mix(static_cast<std::uint64_t>(a) * 0x9E3779B97F4A7C15ULL ^
                                             mix(static_cast<std::uint64_t>(b) + 0x632BE59BD9B4E019ULL)));
    const std::uint64_t h2 = mix(h1 + 0xD1B54A32D192ED03ULL);
    const double u1 = (static_cast<double>(h1 >> 11) + 0.5) * 0x1.0p-53;  // (0, 1)
    const double u2 = static_cast<double>(h2 >> 11) * 0x1.0p-53;
    const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    return sigma_ * std::clamp(z, -3.0, 3.0);
  }

  // Mean of 1 + δ over the rectangle [x0, x1) × [y0, y1) of gas coordinates.
  double factor(double x0, double x1, double y0, double y1) const {
    if (sigma_ <= 0.0) return 1.0;
    double sum = 0.0;
    for (long a = static_cast<long>(std::floor(x0 / cell_)); a * cell_ < x1; ++a) {
      const double wx = std::min(x1, (a + 1) * cell_) - std::max(x0, a * cell_);
      if (wx <= 0.0) continue;
      for (long b = static_cast<long>(std::floor(y0 / cell_)); b * cell_ < y1; ++b) {
        const double wy = std::min(y1, (b + 1) * cell_) - std::max(y0, b * cell_);
        if (wy > 0.0) sum += wx * wy * delta(a, b);
      }
    }
    return 1.0 + sum / ((x1 - x0) * (y1 - y0));
  }

 private:
  static std::uint64_t mix(std::uint64_t z) {  // SplitMix64 finaliser (Steele, Lea & Flood 2014)
    z += 0x9E3779B97F4A7C15ULL;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double sigma_, cell_;
  std::uint64_t seed_;
};

}  // namespace granular::euler
