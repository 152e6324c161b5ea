// The diffusive operator of the Navier–Stokes model (SPEC section 10), dU/dt = -∇·F_v for
// (ρu, ρv, E), with F_v the viscous stress and the heat flux:
//   τ_ij = μ (∂_i u_j + ∂_j u_i - δ_ij ∇·u) + μ_b δ_ij ∇·u,  q = -κ ∇T,
//   F_v(ρu_j) = -τ_ij,  F_v(E) = -τ_ij u_j + q_i  (the pressure tensor P = p I - τ, energy flux E u + P·u + q).
// Gradients at the faces, second order: the normal derivative from the two cells of the face, the
// tangential one (2D) from the average of the two cells' central differences; coefficients and
// velocities at the face as the mean of its two cells. 1D is the planar 2D gas (no y derivatives:
// τ_xx = (μ + μ_b) ∂_x u, τ_xy = μ ∂_x v). Ghost cells come from the run's boundaries, so a
// reflective wall is free-slip and adiabatic (its mirror image makes u, ∂_x v and ∂_x T vanish on the
// face exactly) and carries no energy.
#pragma once
#include <array>
#include <vector>

#include "diffusion/transport.hpp"
#include "grid.hpp"

namespace granular::euler {

// Cell values the operator reads (ghosts included): velocity, temperature and the coefficients.
struct DiffusiveCells {
  std::vector<double> u, v, T, mu, mu_b, kappa;
  void allocate(const Grid& g) {
    for (auto* a : {&u, &v, &T, &mu, &mu_b, &kappa}) a->assign(g.size(), 0.0);
  }
};

// dU/dt of (ρu, ρv, E) on the interior cells, into rate[0..2] (MX, MY, EN order).
void viscous_rate(const Grid& g, const DiffusiveCells& c, std::array<std::vector<double>, 3>& rate);

}  // namespace granular::euler
