// Hydrodynamic modes imposed on the thermalised gas at t = 0, for measuring the transport
// coefficients (SPEC section 10) with the piston at rest: the fundamental of the box between the
// resting piston (x = 0) and the far wall (x = L_x), k = π/L_x, whose cosine has ∂_x = 0 on both
// specular walls (they are free-slip and adiabatic for it); y periodic.
//  * shear: v_y += A cos(k x), a transverse shear mode; it decays at μ k²/ρ;
//  * thermal: every velocity scaled by √(1 + a cos(k x)), a temperature mode at uniform density; its
//    entropy part decays at κ k²/(ρ c_p) (the rest leaves as sound).
#pragma once
#include <cmath>
#include <numbers>
#include <string>

namespace granular::md {

enum class Mode { none, shear, thermal };

inline Mode mode_from_name(const std::string& name) {
  return name == "shear" ? Mode::shear : name == "thermal" ? Mode::thermal : Mode::none;
}

inline double mode_wavenumber(double lx) { return std::numbers::pi / lx; }

// Imposes the mode of amplitude a on every disk of sim at its current time.
template <class Sim>
void impose_mode(Sim& sim, Mode mode, double a) {
  if (mode == Mode::none) return;
  const double k = mode_wavenumber(sim.box().lx);
  sim.set_velocities([=](double x, double, double& vx, double& vy) {
    if (mode == Mode::shear) {
      vy += a * std::cos(k * x);
    } else {
      const double s = std::sqrt(1.0 + a * std::cos(k * x));
      vx *= s;
      vy *= s;
    }
  });
}

}  // namespace granular::md
