// The piston problem of SPEC section 4, in the piston frame: a reflective wall (the piston face) at
// x = 0, the gas entering at x = L with ρ1, T1, u = -u_p; in 2D seeded density perturbations fixed in
// the gas (perturbation.hpp; at fixed T, or pressure-balanced entropy perturbations, SPEC section 9)
// and top/bottom walls. Outputs in the units of SPEC section 1.
#include <algorithm>
#include <cstdio>

#include "closures.hpp"
#include "perturbation.hpp"
#include "problems/problem.hpp"

namespace granular::euler {

Options solver_options(const Flags& f) {
  Options opt;
  opt.eos = f.eos_kind();
  opt.riemann = f.riemann_kind();
  opt.limiter = f.limiter_kind();
  opt.cfl = f.cfl;
  opt.granular = {f.eta, f.eps};
  opt.ideal = {f.gamma};
  opt.model = f.model_kind();
  opt.transport = {true, f.eta, {0.0, 0.0, 0.0}};
  opt.cooling = {f.piston() && opt.eos == EosKind::granular && f.eps < 1.0, f.eta, f.eps, f.ustar, diameter(f.eta),
                 f.eta_elastic};
  return opt;
}

Problem piston_problem(const Flags& f, const Grid& grid, const Options& opt) {
  Problem problem;
  const Perturbation perturbation(f.dim == 2 ? f.perturb : 0.0, f.perturb_cell, static_cast<std::uint64_t>(f.seed));
  // Unshocked gas: ρ1 (1 + δ), u = -u_p, at T1 when t = 0 (code units ρ1 = 1, T1 = 1/2). The gas
  // entering has cooled homogeneously since t = 0 (to cooled_to), as the gas upstream of the shock
  // does in an unbounded box (at u* = 0 Haff's law), not a heat bath at fixed T1.
  const double dx = grid.dx, dy = grid.dy, up = f.up;
  // Entropy mode (SPEC section 9): T0 = T1 Z(η1) / (ρ Z(η1 ρ)), so that p = ρ T0 Z(η1 ρ) = p1 in
  // every cell (a pure entropy wave, advected without an acoustic part); density mode: T0 = T1.
  const bool entropy = f.perturb_mode_kind() == PerturbModeKind::entropy;
  const GranularEos eos = opt.granular;
  auto gas = [perturbation, opt, eos, entropy, dx, dy, up](double x, double y, double t, double cooled_to) {
    const double rho = perturbation.factor(x - 0.5 * dx + up * t, x + 0.5 * dx + up * t, y - 0.5 * dy, y + 0.5 * dy);
    const double T0 = entropy ? kT1 * eos.compressibility(1.0).z / (rho * eos.compressibility(rho).z) : kT1;
    const double T = opt.cooling.on ? opt.cooling.cool(T0, rho, std::max(cooled_to, 0.0)) : T0;
    return PrimState{rho, -up, 0.0, eos.pressure(rho, T)};
  };
  Boundaries& bc = problem.boundaries;
  bc.y_lo = bc.y_hi = f.wall_kind() == WallKind::periodic ? Bc::periodic : Bc::reflective;
  bc.x_lo = Bc::reflective;  // the piston face
  bc.x_hi = Bc::inflow;
  bc.inflow = gas;
  const bool two_d = grid.dim == 2;
  problem.initial = [gas, two_d](double x, double y) { return gas(x, two_d ? y : 0.5, 0.0, 0.0); };
  problem.units = {1.0, kT1, kT1 * z_henderson(f.eta), true};
  // The far boundary feeds undisturbed gas at u = -u_p: once the shock, which brings the gas to
  // rest, gets there, the solution is no longer that of a semi-infinite gas.
  const double length = f.length;
  problem.check = [up, length](double t, double ux_far) {
    if (!(up > 0 && ux_far > -0.5 * up)) return;
    char msg[200];
    std::snprintf(msg, sizeof msg, "the shock reached the inflow boundary x = %g by t = %g: --length is too short for --t-end",
                  length, t);
    throw StateError(msg);
  };
  return problem;
}

}  // namespace granular::euler
