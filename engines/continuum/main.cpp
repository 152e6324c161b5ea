// granular-continuum: the continuum engine of the reproduction of Sirmas & Radulescu (piston-driven
// shocks in granular gases with viscoelastic collisions), SPEC sections 2, 4 and 7: the flags
// (flags.hpp), the grid, the problem's initial state (problems/), the time loop to every output and
// snapshot time, and the output file (outputs/; written to a temporary name, renamed when complete).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli.hpp"
#include "closures.hpp"
#include "flags.hpp"
#include "h5file.hpp"
#include "outputs/profiles.hpp"
#include "parallel.hpp"
#include "problems/problem.hpp"
#include "simulation.hpp"

using namespace granular;
using namespace granular::euler;

namespace {

// nx cells over [0, length), ny over [0, height) in 2D (Flags::grid_cells).
Grid make_grid(const Flags& f) {
  const auto [nx, ny] = f.grid_cells();
  const double dx = f.length / nx, dy = f.dim == 2 ? f.height / ny : 1.0;
  return Grid::make(static_cast<int>(f.dim), static_cast<int>(nx), static_cast<int>(ny), dx, dy);
}

// The steps a run would take at the CFL step of t = 0: more than 10^9 is a flag error, not a hang.
// (Behind a shock signal speeds only grow; a gas at rest that cools slows down, and so a contrived
// run of it, over 10^7 time units, may be refused that would have finished.)
void check_steps(const Flags& f, const Simulation& sim, const Cli& cli) {
  const double steps = f.t_end * sim.signal_speed() / f.cfl;
  if (steps <= kMaxSteps) return;
  char msg[300];
  std::snprintf(msg, sizeof msg, "--t-end: the run would take at least %.3g time steps (t-end x the signal speed / "
                "(cfl dx) at t = 0; more than 10^9): check --t-end, --dx%s", steps,
                f.piston() ? ", --up" : ", --left/--right, --gamma");
  cli.fail(msg);
}

// The 2D snapshot times within the run, in order (/snapshots/0, 1, ...; none in 1D).
std::vector<double> snapshot_times(const Flags& f) {
  std::vector<double> snaps;
  for (double t : f.snapshots)
    if (t <= f.t_end && f.dim == 2) snaps.push_back(t);
  std::sort(snaps.begin(), snaps.end());
  return snaps;
}

// Steps to every output time t_k = k Δt_out (the last exactly t_end) and snapshot time, sampling
// the profiles and writing the snapshots; returns the wall seconds.
double run(const Flags& f, Simulation& sim, const Problem& problem, H5Group& snapshots, Profiles& profiles) {
  const long n_out = output_intervals(f.t_end, f.dt_out);
  const std::vector<double> snaps = snapshot_times(f);
  const auto start = std::chrono::steady_clock::now();
  profiles.sample(sim, 0.0, problem.units);
  std::size_t next = 0;
  while (next < snaps.size() && snaps[next] <= 0.0) write_snapshot(snapshots, next++, 0.0, sim, problem.units);
  for (long k = 1; k <= n_out; ++k) {
    const double t_k = k == n_out ? f.t_end : k * f.dt_out;  // (the last exactly t_end: no snapshot lost)
    while (next < snaps.size() && snaps[next] <= t_k) {
      sim.advance_to(snaps[next]);
      write_snapshot(snapshots, next, snaps[next], sim, problem.units);
      ++next;
    }
    sim.advance_to(t_k);
    profiles.sample(sim, t_k, problem.units);
    problem.check(t_k, profiles.ux.back());
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  Flags f;
  Cli cli("granular-continuum", "Second-order Godunov solver of the granular Euler equations (SPEC section 4)");
  declare_flags(cli, f);
  cli.parse(argc, argv);
  try {
    set_threads(static_cast<int>(f.threads));
    const Grid grid = make_grid(f);
    const Options opt = solver_options(f);
    const Problem problem = f.piston() ? piston_problem(f, grid, opt) : riemann_problem(f);
    Simulation sim(grid, opt, problem.boundaries);
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) sim.set_primitive(i, j, problem.initial(grid.xc(i), grid.yc(j)));
    sim.initialise(0.0);
    check_steps(f, sim, cli);

    H5File file(f.out);
    file.provenance("granular-continuum", cli.parameters());
    H5Group snapshots = file.root().group("snapshots");
    Profiles profiles;
    const double measured = run(f, sim, problem, snapshots, profiles);
    const double wall = f.timing == "on" ? measured : 0.0;
    profiles.write(file.root(), grid, problem.units);
    const double updates = static_cast<double>(sim.cell_updates());
    file.root().attributes({{"d", diameter(f.eta)},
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
                            {"seeded_rms", grid.dim == 2 ? profiles.seeded_rms : 0.0},  // (SPEC section 9)
                            {"snapshots_written", snapshot_times(f)},  // (/snapshots/<i> in this order; none in 1D)
                            {"steps", static_cast<std::int64_t>(sim.steps())},
                            {"transport", std::string(opt.model == ModelKind::navier_stokes
                                                          ? "Enskog, smooth elastic hard disks (Gass 1971; Garzo & Dufty 1999, d = 2)"
                                                          : "none")},
                            {"diffusion_stages", static_cast<std::int64_t>(sim.diffusion_stages())},
                            {"threads_used", static_cast<std::int64_t>(threads())},
                            {"cell_updates", updates},
                            {"wall_seconds", wall},
                            {"cell_updates_per_second", wall > 0 ? updates / wall : 0.0}});
    file.commit();
    std::printf("granular-continuum: %d x %d cells, %ld steps, %.3g s, %.3g cell updates/s -> %s\n", grid.nx, grid.ny,
                sim.steps(), wall, wall > 0 ? updates / wall : 0.0, f.out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "granular-continuum: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
