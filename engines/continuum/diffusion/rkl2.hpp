// Super-time-stepping of the Navier–Stokes model's diffusive terms (SPEC section 10): one step Δt of
// dU/dt = L(U) (diffusion/viscous_flux.hpp) by the second-order Runge–Kutta–Legendre scheme RKL2 of
// Meyer, Balsara & Aslam (2014), J. Comput. Phys. 257, 594, eqs. (16)-(17), as Athena++ uses it:
// s stages, stable for Δt ≤ Δt_FE (s² + s - 2)/4 with Δt_FE the forward-Euler limit, so s grows as
// √(Δt/Δt_FE) instead of Δt/Δt_FE. The stages are written as increments over U^n,
//   D_j = μ_j D_{j-1} + ν_j D_{j-2} + μ̃_j Δt L(U^n + D_{j-1}) + γ̃_j Δt L(U^n),   U^{n+1} = U^n + D_s,
// (the same scheme: μ_j + ν_j + (1 - μ_j - ν_j) = 1), so that a zero operator leaves U unchanged to
// the bit. Each stage evaluates the coefficients at its own state and refills the ghost cells from
// the run's boundaries. The density is not changed (no mass diffusion).
#pragma once
#include <array>
#include <vector>

#include "bvals/boundaries.hpp"
#include "diffusion/transport.hpp"
#include "diffusion/viscous_flux.hpp"
#include "eos/granular.hpp"
#include "grid.hpp"

namespace granular::euler {

class Diffusion {
 public:
  // Advances U (ρu, ρv, E) by dt; the inflow ghosts are those of time t, cooled to cooled_to
  // (Boundaries::apply). Uses f.W (interior and ghosts) as scratch: the caller converts U to W after.
  void step(const GranularEos& eos, const TransportModel& transport, const Grid& g, Fields& f, const Boundaries& bc,
            double t, double cooled_to, double dt);
  long total_stages() const { return total_stages_; }  // over all steps
  int last_stages() const { return last_stages_; }
  // The stages RKL2 needs for dt at the forward-Euler limit dt_fe: the smallest s ≥ 3 with
  // dt ≤ dt_fe (s² + s - 2)/4.
  static int stages_for(double dt, double dt_fe);

 private:
  // Cells (velocity, T, coefficients; ghosts included) of the state U^n + d; returns the
  // forward-Euler limit 1 / (2 max D Σ_d Δx_d^-2), D = max(κ, 2μ + μ_b)/ρ.
  double load(const GranularEos& eos, const TransportModel& transport, const Grid& g, Fields& f, const Boundaries& bc,
              double t, double cooled_to, const std::array<std::vector<double>, 3>* d);
  DiffusiveCells cells_;
  std::array<std::vector<double>, 3> y0_, d_prev_, d_prev2_, rate0_, rate_;
  long total_stages_ = 0;
  int last_stages_ = 0;
};

}  // namespace granular::euler
