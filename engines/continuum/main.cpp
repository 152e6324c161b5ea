// granular-euler: the continuum engine of the reproduction of Sirmas & Radulescu (piston-driven
// shocks in granular gases with viscoelastic collisions), SPEC sections 2, 4 and 7.
//   --problem piston : piston frame, reflective wall (the piston face) at x = 0, gas entering at
//                      x = L with ρ1, T1, u = -u_p; 2D: seeded density perturbations fixed in the
//                      gas, top/bottom walls.  Outputs in the units of SPEC section 1.
//   --problem riemann: a shock-tube problem --left/--right (ρ, u, p) split at --x0, free ends;
//                      outputs in the units of the given states.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "cli.hpp"
#include "closures.hpp"
#include "h5file.hpp"
#include "perturbation.hpp"
#include "simulation.hpp"

using namespace granular;
using namespace granular::euler;

namespace {

// Limits of the flags beyond their physical ranges: speeds whose square still leaves the internal
// energy (T1 = 1/2) above round-off, states far from overflow, fields and steps this machine can do.
constexpr double kMaxSpeed = 1e4, kMaxState = 1e30, kMaxFieldGiB = 8.0, kMaxSteps = 1e9;

struct Flags {
  long dim = 1;
  double eps = 0.95, ustar = 10.0, up = 20.0, eta = 0.012, length = 60.0, height = 17.2, dx = 0.039;
  long cells = 0;
  double t_end = 6.0, dt_out = 0.05, perturb = 0.10, perturb_cell = 0.5;
  long seed = 1;
  std::vector<double> snapshots{0.3, 1.5, 2.7, 3.9};
  std::string problem = "piston", eos = "granular";
  double gamma = 1.4;
  std::vector<double> left{1.0, 0.0, 1.0}, right{0.125, 0.0, 0.1};
  double x0 = 0.5, cfl = 0.4, eta_elastic = 0.0;
  std::string limiter = "vanleer", riemann = "hybrid", walls = "reflective", out = "run.h5", timing = "on";
};

// Output series: y-averaged profiles per output time (1D: the cells themselves). In 2D they are strip
// averages as the MD engine's are over its disks: velocities mass-weighted, and temperatures and
// pressures moments about that mean velocity, so that velocity differences across y count as the
// disks' would (T_xx = <ρT>/<ρ> + <ρ(u - ū)²>/<ρ>, P_xx = <p> + <ρ(u - ū)²>; T, p the half traces).
struct Profiles {
  std::vector<double> time;
  std::vector<double> density, ux, uy, T, Txx, Tyy, p, pxx, c, density_rms;
  void sample(const Simulation& s, double t, double rho_unit, double T_unit, double p_unit) {
    const Grid& g = s.grid();
    time.push_back(t);
    for (int i = 0; i < g.nx; ++i) {
      double m = 0, mu = 0, mv = 0, mT = 0, sp = 0, sc = 0;
      for (int j = 0; j < g.ny; ++j) {
        const PrimState w = s.primitive(i, j);
        m += w.rho;
        mu += w.rho * w.u;
        mv += w.rho * w.v;
        mT += w.rho * s.temperature(i, j);
        sp += w.p;
        sc += s.sound_speed(i, j);
      }
      const double mean = m / g.ny, u_mean = mu / m, v_mean = mv / m;
      double var = 0, sxx = 0, syy = 0;  // Σ (ρ/ρ̄ - 1)², Σ ρ (u - ū)², Σ ρ (v - v̄)²
      for (int j = 0; j < g.ny; ++j) {
        const PrimState w = s.primitive(i, j);
        const double r = w.rho / mean - 1.0, du = w.u - u_mean, dv = w.v - v_mean;
        var += r * r;
        sxx += w.rho * du * du;
        syy += w.rho * dv * dv;
      }
      density.push_back(mean / rho_unit);
      ux.push_back(u_mean);
      uy.push_back(v_mean);
      Txx.push_back((mT + sxx) / m / T_unit);
      Tyy.push_back((mT + syy) / m / T_unit);
      T.push_back((mT + 0.5 * (sxx + syy)) / m / T_unit);
      pxx.push_back((sp + sxx) / g.ny / p_unit);
      p.push_back((sp + 0.5 * (sxx + syy)) / g.ny / p_unit);
      c.push_back(sc / g.ny);
      density_rms.push_back(std::sqrt(var / g.ny));
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  Flags f;
  Cli cli("granular-euler", "Second-order Godunov solver of the granular Euler equations (SPEC section 4)");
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
      .real("--perturb-cell", f.perturb_cell, "side of the perturbation cells (lambda1)", positive())
      .integer("--seed", f.seed, "seed of the perturbations", non_negative())
      .times("--snapshots", f.snapshots, "times of the full 2D fields")
      .word("--problem", f.problem, "problem", {"piston", "riemann"})
      .word("--eos", f.eos, "equation of state", {"granular", "ideal"})
      .real("--gamma", f.gamma, "ideal-gas ratio of specific heats", {1.0, 10.0, true, false})
      .reals("--left", f.left, "Riemann problem: left state rho,u,p", any(), 3)
      .reals("--right", f.right, "Riemann problem: right state rho,u,p", any(), 3)
      .real("--x0", f.x0, "Riemann problem: initial discontinuity", any())
      .real("--cfl", f.cfl, "CFL number (of the sum over directions)", cfl_range)
      .word("--limiter", f.limiter, "slope limiter", {"none", "central", "minmod", "vanleer", "mc", "superbee"})
      .word("--riemann", f.riemann, "Riemann solver (hybrid: HLLC, HLLE across strong shocks)", {"hybrid", "hllc", "hlle"})
      .real("--eta-elastic", f.eta_elastic, "no cooling above this packing fraction (0: off)",
            {0.0, kCloseHexPacking, false, true})
      .word("--walls", f.walls, "top/bottom boundaries (2D)", {"reflective", "periodic"})
      .word("--timing", f.timing, "record wall-clock values (off: zeros, for byte-identical files)", {"on", "off"})
      .output("--out", f.out, "output HDF5 file");
  // Cells along x and y: nx from --cells or --dx (length/nx an integer), square cells in 2D (ny rounded
  // from height/dx); as doubles, so that absurd values are caught by the rule below, not wrapped.
  auto grid_cells = [&] {
    const double nx = f.cells > 0 ? static_cast<double>(f.cells) : std::max(1.0, std::round(f.length / f.dx));
    const double ny = f.dim == 2 ? std::max(1.0, std::round(f.height / (f.length / nx))) : 1.0;
    return std::pair{nx, ny};
  };
  auto cell_side = [&] { return f.length / grid_cells().first; };  // Δx (and about Δy)
  auto state_rule = [&](const char* flag, const std::vector<double>& w) -> std::string {
    if (w.size() == 3 && !(w[0] > 0.0 && w[2] > 0.0 && std::isfinite(w[1])))
      return std::string(flag) + ": density and pressure must be > 0 (rho,u,p)";
    // (products such as ρu² and E must stay far from overflow and round-off)
    if (w.size() == 3 && !(w[0] <= kMaxState && w[2] <= kMaxState && w[0] >= 1.0 / kMaxState &&
                           w[2] >= 1.0 / kMaxState && std::fabs(w[1]) <= kMaxSpeed))
      return std::string(flag) + ": expected 1e-30 <= rho, p <= 1e30 and |u| <= 1e4 (rho,u,p)";
    if (w.size() == 3 && f.eos == "granular" && !(w[0] * f.eta < kCloseHexPacking))
      return std::string(flag) + ": density beyond close packing for --eta (eta * rho < 0.9069)";
    return "";
  };
  cli.rule([&] { return f.problem == "riemann" ? state_rule("--left", f.left) : std::string(); })
      .rule([&] { return f.problem == "riemann" ? state_rule("--right", f.right) : std::string(); })
      .rule([&]() -> std::string {
        if (f.problem == "riemann" && !(f.x0 > 0.0 && f.x0 < f.length)) return "--x0: expected 0 < x0 < length";
        return "";
      })
      .rule([&]() -> std::string {
        if (f.problem == "piston" && f.eos != "granular") return "--eos: the piston problem needs --eos granular";
        return "";
      })
      .rule([&]() -> std::string {
        // The perturbed densities are clipped at ±3σ: 1 - 3σ > 0, and (1 + 3σ) η below close packing.
        if (f.dim == 2 && f.perturb > 0 && !(3 * f.perturb < 1 && (1 + 3 * f.perturb) * f.eta < kCloseHexPacking))
          return "--perturb: the densities 1 ± 3 sigma must stay in (0, 0.9069 / eta)";
        return "";
      })
      .rule([&] { return whole_output_intervals(f.t_end, f.dt_out); })
      .rule([&]() -> std::string {
        // MUSCL needs a few cells: a --dx of the order of the length would make a one-cell grid.
        const auto [nx, ny] = grid_cells();
        if (nx < 4) return std::string(f.cells > 0 ? "--cells" : "--dx") + ": the grid would have " +
                           std::to_string(static_cast<long>(nx)) + " cells along x (at least 4)";
        return "";
      })
      .rule([&]() -> std::string {
        // Square cells in 2D: at least one row of them across the height.
        const double side = cell_side();
        if (f.dim == 2 && std::round(f.height / side) < 1.0) {
          char msg[200];
          std::snprintf(msg, sizeof msg, "--height: %g is below half a cell side (%g of %g): no row of square cells",
                        f.height, 0.5 * side, side);
          return msg;
        }
        return "";
      })
      .rule([&]() -> std::string {
        // Cell indices are 32-bit (at most 2^31 - 1 cells, ghosts included), and the fields
        // (Fields::kBytesPerCell) must fit in memory.
        const auto [nx, ny] = grid_cells();
        const double ghosts = 2 * Grid::kGhosts;
        const double cells = (nx + ghosts) * (f.dim == 2 ? ny + ghosts : 1.0), gib = cells * Fields::kBytesPerCell / (1u << 30);
        const std::string flag = std::string(f.cells > 0 ? "--cells" : "--dx") + (f.dim == 2 ? "/--height" : "");
        char msg[200] = "";
        if (cells > 2147483647.0)
          std::snprintf(msg, sizeof msg, "%s: the grid would have %.3g cells with its ghosts (at most 2^31 - 1)", flag.c_str(), cells);
        else if (gib > kMaxFieldGiB)
          std::snprintf(msg, sizeof msg, "%s: the grid's fields would need %.3g GiB (more than %g)", flag.c_str(), gib, kMaxFieldGiB);
        return msg;
      })
      .rule([&]() -> std::string {
        // Each grid cell (and each inflow ghost cell, every step) averages the (Δx / cell)² perturbation
        // cells it covers: at most 100.
        if (f.dim == 2 && f.perturb > 0 && f.perturb_cell < 0.1 * cell_side())
          return "--perturb-cell: below a tenth of a grid cell (each cell would average over more than 100 of them, every step at the inflow)";
        return "";
      })
      .rule([&]() -> std::string {
        // The profile series (10 per cell column and output time, 8 bytes each) must fit in memory.
        const double bytes = 80.0 * grid_cells().first * (std::floor(f.t_end / f.dt_out) + 1);
        if (bytes > 4.0 * (1u << 30))
          return "--dt-out: the profiles would need " + std::to_string(bytes / (1u << 30)) +
                 " GiB (more than 4): raise --dt-out";
        return "";
      });
  cli.parse(argc, argv);

  try {
    // Grid: nx cells over [0, length), ny over [0, height) in 2D (grid_cells).
    const auto [nx_cells, ny_cells] = grid_cells();
    const long nx = static_cast<long>(nx_cells), ny = static_cast<long>(ny_cells);
    const double dx = f.length / nx;
    const double dy = f.dim == 2 ? f.height / ny : 1.0;
    const Grid grid = Grid::make(static_cast<int>(f.dim), static_cast<int>(nx), static_cast<int>(ny), dx, dy);

    Options opt;
    opt.eos = f.eos;
    opt.riemann = f.riemann;
    opt.limiter = f.limiter;
    opt.cfl = f.cfl;
    opt.granular = {f.eta, f.eps};
    opt.ideal = {f.gamma};
    const double d = diameter(f.eta);
    const bool piston = f.problem == "piston";
    opt.cooling = {piston && f.eos == "granular" && f.eps < 1.0, f.eta, f.eps, f.ustar, d, f.eta_elastic};

    Boundaries bc;
    const Bc walls = f.walls == "periodic" ? Bc::periodic : Bc::reflective;
    bc.y_lo = bc.y_hi = walls;
    const Perturbation perturbation(f.dim == 2 ? f.perturb : 0.0, f.perturb_cell, static_cast<std::uint64_t>(f.seed));
    // Unshocked gas: ρ1 (1 + δ), u = -u_p, at T1 when t = 0 (code units ρ1 = 1, T1 = 1/2). The gas
    // entering has cooled homogeneously since t = 0 (to cooled_to), as the gas upstream of the shock
    // does in an unbounded box (at u* = 0 Haff's law; a fixed T1 was a heat bath at the far end).
    auto gas = [&](double x, double y, double t, double cooled_to) {
      const double rho = perturbation.factor(x - 0.5 * dx + f.up * t, x + 0.5 * dx + f.up * t, y - 0.5 * dy,
                                             y + 0.5 * dy);
      const double T = opt.cooling.on ? opt.cooling.cool(kT1, rho, std::max(cooled_to, 0.0)) : kT1;
      return PrimState{rho, -f.up, 0.0, opt.granular.pressure(rho, T)};
    };
    if (piston) {
      bc.x_lo = Bc::reflective;  // the piston face
      bc.x_hi = Bc::inflow;
      bc.inflow = gas;
    } else {
      bc.x_lo = bc.x_hi = Bc::outflow;
    }
    Simulation sim(grid, opt, bc);
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) {
        if (piston) {
          sim.set_primitive(i, j, gas(grid.xc(i), grid.dim == 2 ? grid.yc(j) : 0.5, 0.0, 0.0));
        } else {
          const auto& w = grid.xc(i) < f.x0 ? f.left : f.right;
          sim.set_primitive(i, j, {w[0], w[1], 0.0, w[2]});
        }
      }
    sim.initialise(0.0);
    // The steps a run would take at the CFL step of t = 0: more than 10^9 is a flag error, not a hang.
    // (Behind a shock signal speeds only grow; a gas at rest that cools slows down, and so a contrived
    // run of it, over 10^7 time units, may be refused that would have finished.)
    if (const double steps = f.t_end * sim.signal_speed() / f.cfl; steps > kMaxSteps) {
      char msg[300];
      std::snprintf(msg, sizeof msg, "--t-end: the run would take at least %.3g time steps (t-end x the signal speed / "
                    "(cfl dx) at t = 0; more than 10^9): check --t-end, --dx%s", steps,
                    piston ? ", --up" : ", --left/--right, --gamma");
      cli.fail(msg);
    }

    // Units of the outputs (SPEC section 1): ρ/ρ1, T/T1, p/p1 with p1 = ρ1 T1 Z_H(η1).
    const double rho_unit = 1.0, T_unit = piston ? kT1 : 1.0, p_unit = piston ? kT1 * z_henderson(f.eta) : 1.0;

    // Output times t_k = k Δt_out and snapshot times, in order.
    const long n_out = output_intervals(f.t_end, f.dt_out);
    std::vector<double> snaps;
    for (double t : f.snapshots)
      if (t <= f.t_end && f.dim == 2) snaps.push_back(t);
    std::sort(snaps.begin(), snaps.end());

    granular::H5File file(f.out);
    file.provenance("granular-euler", cli.parameters());
    H5Group snap_root = file.root().group("snapshots");
    // Units: SPEC section 1 for the piston; a Riemann problem is in the units of its given states.
    auto unit = [&](const char* spec_unit) { return std::string(piston ? spec_unit : "code (of --left, --right)"); };
    auto write_snapshot = [&](std::size_t index, double t) {
      H5Group s = snap_root.group(std::to_string(index));
      s.attribute("time", t);
      std::vector<double> xs(grid.nx), ys(grid.ny), rho(grid.cells()), T(grid.cells()), u(grid.cells()),
          v(grid.cells());
      for (int i = 0; i < grid.nx; ++i) xs[i] = grid.xc(i);
      for (int j = 0; j < grid.ny; ++j) ys[j] = grid.yc(j);
      for (int i = 0; i < grid.nx; ++i)
        for (int j = 0; j < grid.ny; ++j) {
          const std::size_t k = static_cast<std::size_t>(i) * grid.ny + j;
          const PrimState w = sim.primitive(i, j);
          rho[k] = w.rho / rho_unit;
          T[k] = sim.temperature(i, j) / T_unit;
          u[k] = w.u;
          v[k] = w.v;
        }
      s.coordinate("x", xs, unit("lambda1"), "distance from the piston face");
      s.coordinate("y", ys, unit("lambda1"), "transverse position");
      s.variable("density", {"x", "y"}, rho, unit("rho1"), "density");
      s.variable("T", {"x", "y"}, T, unit("T1"), "granular temperature");
      s.variable("ux", {"x", "y"}, u, unit("u_rms1"), "velocity along x, piston frame");
      s.variable("uy", {"x", "y"}, v, unit("u_rms1"), "velocity along y");
    };

    Profiles prof;
    const auto start = std::chrono::steady_clock::now();
    prof.sample(sim, 0.0, rho_unit, T_unit, p_unit);
    std::size_t next_snap = 0;
    while (next_snap < snaps.size() && snaps[next_snap] <= 0.0) write_snapshot(next_snap++, 0.0);
    for (long k = 1; k <= n_out; ++k) {
      const double t_k = k == n_out ? f.t_end : k * f.dt_out;  // (the last exactly t_end: no snapshot lost)
      while (next_snap < snaps.size() && snaps[next_snap] <= t_k) {
        sim.advance_to(snaps[next_snap]);
        write_snapshot(next_snap, snaps[next_snap]);
        ++next_snap;
      }
      sim.advance_to(t_k);
      prof.sample(sim, t_k, rho_unit, T_unit, p_unit);
      // The far boundary feeds undisturbed gas at u = -u_p: once the shock, which brings the gas to
      // rest, gets there, the solution is no longer that of a semi-infinite gas.
      if (piston && f.up > 0 && prof.ux.back() > -0.5 * f.up) {
        char msg[200];
        std::snprintf(msg, sizeof msg, "the shock reached the inflow boundary x = %g by t = %g: --length is too short for --t-end",
                      f.length, t_k);
        throw StateError(msg);
      }
    }
    const double wall = f.timing == "on" ? std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() : 0.0;

    H5Group g = file.root().group("profiles");
    std::vector<double> xs(grid.nx);
    for (int i = 0; i < grid.nx; ++i) xs[i] = grid.xc(i);
    g.coordinate("time", prof.time, unit("lambda1/u_rms1"), "time since the piston started");
    g.coordinate("x", xs, unit("lambda1"), "cell centre, distance from the piston face");
    const std::vector<std::string> tx{"time", "x"};
    g.variable("density", tx, prof.density, unit("rho1"), "density (y-averaged in 2D)");
    g.variable("ux", tx, prof.ux, unit("u_rms1"), "velocity along x, piston frame (mass-weighted)");
    g.variable("uy", tx, prof.uy, unit("u_rms1"), "velocity along y (mass-weighted)");
    g.variable("T", tx, prof.T, unit("T1"), "granular temperature (2D: about the strip's mean velocity)");
    g.variable("Txx", tx, prof.Txx, unit("T1"), "T + velocity variance along x across y (1D: T)");
    g.variable("Tyy", tx, prof.Tyy, unit("T1"), "T + velocity variance along y across y (1D: T)");
    g.variable("p", tx, prof.p, unit("p1"), "pressure from the EOS (2D: + the half trace of the Reynolds stress across y)");
    g.variable("pxx", tx, prof.pxx, unit("p1"), "p_xx (EOS + Reynolds stress across y; 1D: p)");
    g.variable("c", tx, prof.c, unit("u_rms1"), "EOS sound speed c^2 = T[Z + eta Z' + Z^2]");
    if (grid.dim == 2) g.variable("density_rms", tx, prof.density_rms, "1", "RMS over y of rho/mean_y(rho) - 1");

    const double updates = static_cast<double>(sim.cell_updates());
    file.root().attributes({{"d", d},
                            {"lx", f.length},
                            {"ly", grid.dim == 2 ? f.height : 0.0},
                            {"nx", static_cast<std::int64_t>(grid.nx)},
                            {"ny", static_cast<std::int64_t>(grid.ny)},
                            {"dx_cell", grid.dx},
                            {"dy_cell", grid.dim == 2 ? grid.dy : 0.0},
                            {"p1_code", kT1 * z_henderson(f.eta)},
                            {"T1_code", kT1},
                            {"cooling", std::string(opt.cooling.on ? "on" : "off")},
                            {"perturbation_statistic", std::string("standard deviation")},
                            {"snapshots_written", snaps},  // (/snapshots/<i> in this order; none in 1D)
                            {"steps", static_cast<std::int64_t>(sim.steps())},
                            {"cell_updates", updates},
                            {"wall_seconds", wall},
                            {"cell_updates_per_second", wall > 0 ? updates / wall : 0.0}});
    file.commit();
    std::printf("granular-euler: %ld x %ld cells, %ld steps, %.3g s, %.3g cell updates/s -> %s\n", nx, ny,
                sim.steps(), wall, wall > 0 ? updates / wall : 0.0, f.out.c_str());
  } catch (const StateError& e) {
    std::fprintf(stderr, "granular-euler: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "granular-euler: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
