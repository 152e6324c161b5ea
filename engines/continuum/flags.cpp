// The flags of granular-continuum and their checks (see flags.hpp).
#include "flags.hpp"

#include <cmath>
#include <cstdio>

#include "closures.hpp"
#include "grid.hpp"

namespace granular::euler {

std::pair<double, double> Flags::grid_cells() const {
  const double nx = cells > 0 ? static_cast<double>(cells) : std::max(1.0, std::round(length / dx));
  const double ny = dim == 2 ? std::max(1.0, std::round(height / (length / nx))) : 1.0;
  return {nx, ny};
}

namespace {

// A Riemann problem's state (rho, u, p): positive, far from overflow, below close packing.
std::string check_state(const Flags& f, const char* flag, const std::vector<double>& w) {
  if (f.piston() || w.size() != 3) return "";
  if (!(w[0] > 0.0 && w[2] > 0.0 && std::isfinite(w[1]))) return std::string(flag) + ": density and pressure must be > 0 (rho,u,p)";
  // (products such as ρu² and E must stay far from overflow and round-off)
  if (!(w[0] <= kMaxState && w[2] <= kMaxState && w[0] >= 1.0 / kMaxState && w[2] >= 1.0 / kMaxState &&
        std::fabs(w[1]) <= kMaxSpeed))
    return std::string(flag) + ": expected 1e-30 <= rho, p <= 1e30 and |u| <= 1e4 (rho,u,p)";
  if (f.eos_kind() == EosKind::granular && !(w[0] * f.eta < kCloseHexPacking))
    return std::string(flag) + ": density beyond close packing for --eta (eta * rho < 0.9069)";
  return "";
}

std::string check_problem(const Flags& f) {
  if (!f.piston() && !(f.x0 > 0.0 && f.x0 < f.length)) return "--x0: expected 0 < x0 < length";
  if (f.piston() && f.eos_kind() != EosKind::granular) return "--eos: the piston problem needs --eos granular";
  if (f.model_kind() == ModelKind::navier_stokes && f.eos_kind() != EosKind::granular)
    return "--model: navier-stokes needs --eos granular (Enskog coefficients of hard disks)";
  // The perturbed densities are clipped at ±3σ: 1 - 3σ > 0, and (1 + 3σ) η below close packing.
  if (f.dim == 2 && f.perturb > 0 && !(3 * f.perturb < 1 && (1 + 3 * f.perturb) * f.eta < kCloseHexPacking))
    return "--perturb: the densities 1 ± 3 sigma must stay in (0, 0.9069 / eta)";
  return "";
}

std::string check_grid(const Flags& f) {
  const auto [nx, ny] = f.grid_cells();
  // MUSCL needs a few cells: a --dx of the order of the length would make a one-cell grid.
  if (nx < 4)
    return std::string(f.cells > 0 ? "--cells" : "--dx") + ": the grid would have " + std::to_string(static_cast<long>(nx)) +
           " cells along x (at least 4)";
  char msg[200] = "";
  // Square cells in 2D: at least one row of them across the height.
  const double side = f.cell_side();
  if (f.dim == 2 && std::round(f.height / side) < 1.0) {
    std::snprintf(msg, sizeof msg, "--height: %g is below half a cell side (%g of %g): no row of square cells", f.height,
                  0.5 * side, side);
    return msg;
  }
  // Cell indices are 32-bit (at most 2^31 - 1 cells, ghosts included), and the fields
  // (Fields::kBytesPerCell) must fit in memory.
  const double ghosts = 2 * Grid::kGhosts;
  const double cells = (nx + ghosts) * (f.dim == 2 ? ny + ghosts : 1.0), gib = cells * Fields::kBytesPerCell / (1u << 30);
  const std::string flag = std::string(f.cells > 0 ? "--cells" : "--dx") + (f.dim == 2 ? "/--height" : "");
  if (cells > 2147483647.0)
    std::snprintf(msg, sizeof msg, "%s: the grid would have %.3g cells with its ghosts (at most 2^31 - 1)", flag.c_str(), cells);
  else if (gib > kMaxFieldGiB)
    std::snprintf(msg, sizeof msg, "%s: the grid's fields would need %.3g GiB (more than %g)", flag.c_str(), gib, kMaxFieldGiB);
  return msg;
}

std::string check_outputs(const Flags& f) {
  // Each grid cell (and each inflow ghost cell, every step) averages the (Δx / cell)² perturbation
  // cells it covers: at most 100.
  if (f.dim == 2 && f.perturb > 0 && f.perturb_cell < 0.1 * f.cell_side())
    return "--perturb-cell: below a tenth of a grid cell (each cell would average over more than 100 of them, every step at the inflow)";
  // The profile series (10 per cell column and output time, 8 bytes each) must fit in memory.
  const double bytes = 80.0 * f.grid_cells().first * (std::floor(f.t_end / f.dt_out) + 1);
  if (bytes > 4.0 * (1u << 30))
    return "--dt-out: the profiles would need " + std::to_string(bytes / (1u << 30)) + " GiB (more than 4): raise --dt-out";
  return "";
}

}  // namespace

void declare_flags(Cli& cli, Flags& f) {
  const Range dims{1.0, 2.0, false, false}, cfl_range{0.0, 1.0, true, false};
  cli.integer("--dim", f.dim, "spatial dimension", dims)
      .real("--eps", f.eps, "coefficient of restitution", restitution())
      .real("--ustar", f.ustar, "impact-velocity threshold u*/u_rms1 (0: purely inelastic)", non_negative())
      .real("--up", f.up, "piston speed u_p/u_rms1", {0.0, kMaxSpeed, false, false})
      .real("--eta", f.eta, "initial packing fraction", packing())
      .real("--length", f.length, "domain length in x (lambda1)", positive())
      .real("--height", f.height, "domain height in y (lambda1, 2D)", positive())
      .real("--dx", f.dx, "cell size (lambda1; rounded so that length/dx is an integer)", positive())
      .integer("--cells", f.cells, "cells along x (overrides --dx when > 0)", non_negative())
      .real("--t-end", f.t_end, "final time (lambda1/u_rms1)", non_negative())
      .real("--dt-out", f.dt_out, "interval of the profile output", positive())
      .real("--perturb", f.perturb, "standard deviation of the 2D density perturbations", non_negative())
      .word("--perturb-mode", f.perturb_mode,
            "2D perturbations: density (rho x (1 + delta) at fixed T) or entropy (and T so that p is unchanged)",
            names(kPerturbModeNames))
      .real("--perturb-cell", f.perturb_cell, "side of the perturbation cells (lambda1)", positive())
      .integer("--seed", f.seed, "seed of the perturbations", non_negative())
      .times("--snapshots", f.snapshots, "times of the full 2D fields")
      .word("--problem", f.problem, "problem", names(kProblemNames))
      .word("--model", f.model, "continuum model (navier-stokes: Enskog viscosity and heat conduction)",
            names(kModelNames))
      .word("--eos", f.eos, "equation of state", names(kEosNames))
      .real("--gamma", f.gamma, "ideal-gas ratio of specific heats", {1.0, 10.0, true, false})
      .reals("--left", f.left, "Riemann problem: left state rho,u,p", any(), 3)
      .reals("--right", f.right, "Riemann problem: right state rho,u,p", any(), 3)
      .real("--x0", f.x0, "Riemann problem: initial discontinuity", any())
      .real("--cfl", f.cfl, "CFL number (of the sum over directions)", cfl_range)
      .word("--limiter", f.limiter, "slope limiter", names(kLimiterNames))
      .word("--riemann", f.riemann, "Riemann solver (hybrid: HLLC, HLLE across strong shocks)", names(kRiemannNames))
      .real("--eta-elastic", f.eta_elastic, "no cooling above this packing fraction (0: off)",
            {0.0, kCloseHexPacking, false, true})
      .word("--walls", f.walls, "top/bottom boundaries (2D)", names(kWallNames))
      .integer("--threads", f.threads, "OpenMP threads over the grid (0: all cores; results identical for any)",
               {0.0, 4096.0, false, false})
      .word("--timing", f.timing, "record wall-clock values (off: zeros, for byte-identical files)", {"on", "off"})
      .output("--out", f.out, "output HDF5 file");
  cli.rule([&f] { return check_state(f, "--left", f.left); })
      .rule([&f] { return check_state(f, "--right", f.right); })
      .rule([&f] { return check_problem(f); })
      .rule([&f] { return whole_output_intervals(f.t_end, f.dt_out); })
      .rule([&f] { return check_grid(f); })
      .rule([&f] { return check_outputs(f); });
}

}  // namespace granular::euler
