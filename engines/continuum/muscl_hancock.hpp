// One unsplit MUSCL-Hancock step (Toro, "Riemann Solvers and Numerical Methods for Fluid
// Dynamics", 3rd ed., section 14.4, in primitive variables; van Leer 1984), for any EOS, Riemann
// solver and limiter, in 1D and 2D from the same code:
//  1. limited slopes Δ_x W, Δ_y W of the primitive variables (ρ, u, v, p) per cell;
//  2. half-step predictor at the cell centre from the quasi-linear primitive equations,
//     W^{n+1/2} = W - (Δt/2Δx) A_x Δ_x W - (Δt/2Δy) A_y Δ_y W, with the pressure equation
//     p_t + u·∇p + ρc²∇·u = 0 (c² the EOS sound speed, valid for any EOS);
//     a cell whose predicted face values are not physical falls back to first order;
//  3. face states W^{n+1/2} ± Δ/2, a Riemann flux per face, one pencil (row of faces) at a time,
//     the same routine for x and y faces (the y pencil runs along x with stride NX), tiles of
//     pencils on the threads (parallel.hpp); a solver with
//     a shock sensor (rsolvers/hybrid.hpp, set by Solver::prepare) also learns whether a face runs
//     across a strong shock;
//  4. conservative update of U from both directions' fluxes.
// Templates are instantiated per (EOS, solver, limiter) and chosen once per run, so there is no
// run-time dispatch inside the loops.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "grid.hpp"
#include "parallel.hpp"
#include "rsolvers/state.hpp"

namespace granular::euler {

template <class Eos, class Limiter>
void predict(const Eos& eos, const Grid& g, Fields& f, double dt) {
  const int NX = g.NX();
  const bool two_d = g.dim == 2;
  const double hx = 0.5 * dt / g.dx, hy = 0.5 * dt / g.dy;
  const int jx = two_d ? 1 : 0;  // one ghost layer of predicted states around the interior
  const double* W[4] = {f.W[0].data(), f.W[1].data(), f.W[2].data(), f.W[3].data()};
  double* Wh[4] = {f.Wh[0].data(), f.Wh[1].data(), f.Wh[2].data(), f.Wh[3].data()};
  double* Sx[4] = {f.Sx[0].data(), f.Sx[1].data(), f.Sx[2].data(), f.Sx[3].data()};
  double* Sy[4] = {f.Sy[0].data(), f.Sy[1].data(), f.Sy[2].data(), f.Sy[3].data()};
  Tiles(-jx, g.ny + jx, -1, g.nx + 1).run([&](long, int j, int a, int b) {
    const int k0 = g.index(0, j);
    for (int i = a; i < b; ++i) {
      const int k = k0 + i;
      double sx[4], sy[4] = {0, 0, 0, 0};
      for (int q = 0; q < 4; ++q) sx[q] = Limiter::slope(W[q][k] - W[q][k - 1], W[q][k + 1] - W[q][k]);
      if (two_d)
        for (int q = 0; q < 4; ++q) sy[q] = Limiter::slope(W[q][k] - W[q][k - NX], W[q][k + NX] - W[q][k]);
      const double rho = W[PRHO][k], u = W[PU][k], v = W[PV][k], p = W[PP][k];
      const double rc2 = rho * eos.sound_speed2(rho, p), irho = 1.0 / rho;
      double wh[4];
      wh[PRHO] = rho - hx * (u * sx[PRHO] + rho * sx[PU]) - hy * (v * sy[PRHO] + rho * sy[PV]);
      wh[PU] = u - hx * (u * sx[PU] + sx[PP] * irho) - hy * (v * sy[PU]);
      wh[PV] = v - hx * (u * sx[PV]) - hy * (v * sy[PV] + sy[PP] * irho);
      wh[PP] = p - hx * (u * sx[PP] + rc2 * sx[PU]) - hy * (v * sy[PP] + rc2 * sy[PV]);
      // Every face value of this cell must be a physical state, else first order here.
      const double dr = 0.5 * std::max(std::fabs(sx[PRHO]), std::fabs(sy[PRHO]));
      const double dp = 0.5 * std::max(std::fabs(sx[PP]), std::fabs(sy[PP]));
      const bool ok = wh[PRHO] - dr > 0.0 && wh[PP] - dp > 0.0 && eos.admissible(wh[PRHO] + dr);
      for (int q = 0; q < 4; ++q) {
        Wh[q][k] = ok ? wh[q] : W[q][k];
        Sx[q][k] = ok ? sx[q] : 0.0;
        Sy[q][k] = ok ? sy[q] : 0.0;
      }
    }
  });
}

// Fluxes through n faces of one pencil: face m lies between cells k0 + m - stride and k0 + m.
// `normal` is the primitive index of the velocity normal to the faces (PU or PV); `across` flags
// the cells in a strong shock running along the faces (shock_y for x faces, shock_x for y faces).
template <class Eos, class Solver>
void pencil_fluxes(const Eos& eos, const Fields& f, const std::array<std::vector<double>, 4>& S, int k0, int n,
                   int stride, int normal, const std::vector<std::uint8_t>& across, Flux* out) {
  const int tangent = normal == PU ? PV : PU;
  const double *rh = f.Wh[PRHO].data(), *un = f.Wh[normal].data(), *ut = f.Wh[tangent].data(),
               *pp = f.Wh[PP].data();
  const double *sr = S[PRHO].data(), *sn = S[normal].data(), *st = S[tangent].data(), *sp = S[PP].data();
  for (int m = 0; m < n; ++m) {
    const int kr = k0 + m, kl = kr - stride;
    const FaceState l{rh[kl] + 0.5 * sr[kl], un[kl] + 0.5 * sn[kl], ut[kl] + 0.5 * st[kl], pp[kl] + 0.5 * sp[kl]};
    const FaceState r{rh[kr] - 0.5 * sr[kr], un[kr] - 0.5 * sn[kr], ut[kr] - 0.5 * st[kr], pp[kr] - 0.5 * sp[kr]};
    bool transverse_shock = false;
    if constexpr (Solver::kShockSensor) transverse_shock = across[kl] | across[kr];
    out[m] = Solver::flux(eos, l, r, transverse_shock);
  }
}

// Faces of the step: x faces (i, j) between cells i-1 and i, (nx + 1) per row; y faces (i, j)
// between rows j-1 and j, ny + 1 rows of nx. All fluxes are computed first, then the cells updated.
struct FaceFluxes {
  std::vector<Flux> x, y;
};

template <class Eos, class Solver, class Limiter>
void muscl_hancock_step(const Eos& eos, const Grid& g, Fields& f, double dt, FaceFluxes& faces) {
  predict<Eos, Limiter>(eos, g, f, dt);
  Solver::prepare(eos, g, f);  // (the hybrid's shock sensor; nothing for the others)
  const int nfx = g.nx + 1;
  faces.x.resize(static_cast<std::size_t>(nfx) * g.ny);
  double* U[4] = {f.U[0].data(), f.U[1].data(), f.U[2].data(), f.U[3].data()};
  Flux* Fx = faces.x.data();
  Tiles(0, g.ny, 0, nfx).run([&](long, int j, int a, int b) {
    pencil_fluxes<Eos, Solver>(eos, f, f.Sx, g.index(a, j), b - a, 1, PU, f.shock_y, Fx + j * nfx + a);
  });
  const double ax = dt / g.dx;
  Tiles(0, g.ny, 0, g.nx).run([&](long, int j, int a, int b) {
    const int k0 = g.index(0, j);
    const Flux* row = Fx + j * nfx;
    for (int i = a; i < b; ++i) {
      const Flux &l = row[i], &r = row[i + 1];
      U[RHO][k0 + i] -= ax * (r.mass - l.mass);
      U[MX][k0 + i] -= ax * (r.mom_n - l.mom_n);
      U[MY][k0 + i] -= ax * (r.mom_t - l.mom_t);
      U[EN][k0 + i] -= ax * (r.energy - l.energy);
    }
  });
  if (g.dim != 2) return;
  // y faces: the pencil of faces between rows j-1 and j, j = 0..ny, runs along x (stride NX).
  const int NX = g.NX();
  faces.y.resize(static_cast<std::size_t>(g.nx) * (g.ny + 1));
  Flux* Fy = faces.y.data();
  Tiles(0, g.ny + 1, 0, g.nx).run([&](long, int j, int a, int b) {
    pencil_fluxes<Eos, Solver>(eos, f, f.Sy, g.index(a, j), b - a, NX, PV, f.shock_x, Fy + j * g.nx + a);
  });
  // A cell gains its lower face's flux, then loses its upper face's (y normal: mom_n is ρv).
  const double ay = dt / g.dy;
  Tiles(0, g.ny, 0, g.nx).run([&](long, int j, int a, int b) {
    const int k0 = g.index(0, j);
    const Flux *lo = Fy + j * g.nx, *hi = lo + g.nx;
    for (int i = a; i < b; ++i) {
      U[RHO][k0 + i] += ay * lo[i].mass;
      U[MY][k0 + i] += ay * lo[i].mom_n;
      U[MX][k0 + i] += ay * lo[i].mom_t;
      U[EN][k0 + i] += ay * lo[i].energy;
      U[RHO][k0 + i] -= ay * hi[i].mass;
      U[MY][k0 + i] -= ay * hi[i].mom_n;
      U[MX][k0 + i] -= ay * hi[i].mom_t;
      U[EN][k0 + i] -= ay * hi[i].energy;
    }
  });
}

}  // namespace granular::euler
