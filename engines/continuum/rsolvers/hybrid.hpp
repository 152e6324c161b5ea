// HLLC with HLLE on the faces that run across a strong shock: the cure of J. J. Quirk (1994), "A
// contribution to the great Riemann solver debate", Int. J. Numer. Methods Fluids 18, 555, for the
// odd-even decoupling (carbuncle) of low-dissipation solvers at grid-aligned shocks. HLLC resolves
// contacts exactly, so it has no dissipation along a shock front: a planar piston shock breaks up
// into a zigzag of two-cell wavelength across y, seeded by round-off. HLLE damps it.
//  1. A cell is in a strong shock along x if the pressures of its x neighbours differ by more than a
//     factor kStrongShock and the flow is compressed there by more than the smaller of their sound
//     speeds (u_{i-1} - u_{i+1} > c: a shock of Mach number above about 2); likewise along y. In
//     unshocked gas, perturbed or not, velocity differences are a fraction of c and it never fires.
//  2. A y face next to a cell in an x shock takes the HLLE flux (its states differ little, so HLLE
//     costs no accuracy there); so does an x face next to a y shock; every other face HLLC.
// In 1D there are no y faces: the fluxes are those of HLLC, bit for bit.
#pragma once
#include <algorithm>
#include <cstdint>

#include "grid.hpp"
#include "parallel.hpp"
#include "rsolvers/hllc.hpp"
#include "rsolvers/hlle.hpp"

namespace granular::euler {

// Pressure ratio across a cell above which it can count as in a strong shock (with the compression
// of step 1), well below the jump across a piston shock spread over two or three cells.
inline constexpr double kStrongShock = 2.0;

// Step 1: flags shock_x, shock_y of the interior cells and one ghost layer, from the primitive
// state W at time n (ghosts filled).
template <class Eos>
void mark_strong_shocks(const Eos& eos, const Grid& g, Fields& f) {
  const int NX = g.NX();
  const double *rho = f.W[PRHO].data(), *p = f.W[PP].data(), *u = f.W[PU].data(), *v = f.W[PV].data();
  auto c2 = [&](int k) { return eos.sound_speed2(rho[k], p[k]); };
  // neighbours a (lower) and b (upper) along one axis, with velocities wa, wb along it
  auto shocked = [&](int a, int b, double wa, double wb) {
    const double compression = wa - wb;
    return std::max(p[a], p[b]) > kStrongShock * std::min(p[a], p[b]) && compression > 0.0 &&
           compression * compression > std::min(c2(a), c2(b));
  };
  Tiles(-1, g.ny + 1, -1, g.nx + 1).run([&](long, int j, int a, int b) {
    const int k0 = g.index(0, j);
    for (int k = k0 + a; k < k0 + b; ++k) {
      f.shock_x[k] = shocked(k - 1, k + 1, u[k - 1], u[k + 1]);
      f.shock_y[k] = shocked(k - NX, k + NX, v[k - NX], v[k + NX]);
    }
  });
}

struct SolverHybrid {
  static constexpr bool kShockSensor = true;
  // Before the fluxes of a step: step 1 (1D has no y faces and no y shocks, so the flags stay 0).
  template <class Eos>
  static void prepare(const Eos& eos, const Grid& g, Fields& f) {
    if (g.dim == 2) mark_strong_shocks(eos, g, f);
  }
  // Step 2: transverse_shock says whether either cell of the face is in a shock running along it.
  template <class Eos>
  static Flux flux(const Eos& eos, const FaceState& l, const FaceState& r, bool transverse_shock) {
    return transverse_shock ? hlle_flux(eos, l, r) : hllc_flux(eos, l, r);
  }
};

static_assert(RiemannSolver<SolverHybrid>);

}  // namespace granular::euler
