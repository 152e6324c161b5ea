// The flags of granular-md and their checks (see flags.hpp).
#include "run/flags.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "closures.hpp"
#include "scheduler/simulation.hpp"
#include "setup/setup.hpp"

namespace granular::md {

std::vector<double> Flags::snapshots_in_run() const {
  std::vector<double> times;
  for (const double ts : snapshots)
    if (ts <= t_end + 1e-12) times.push_back(ts);
  return times;
}

SamplerConfig Flags::sampler_config() const {
  const double n1 = number_density(eta);
  return SamplerConfig{dx, n1, n1 * kT1 * z_henderson(eta), up, static_cast<std::size_t>(output_intervals(t_end, dt_out)) + 1,
                       snapshots_in_run().size()};
}

namespace {

// The box: at least 3 disk diameters high (5 with periodic walls) and long.
std::string check_box(const Flags& f) {
  const double d = diameter(f.eta), lx = gas_box(f.n, f.eta, f.ly, false).lx;
  if (f.ly < 3 * d) return "--ly: must be at least 3 disk diameters (" + std::to_string(3 * d) + ")";
  const int rows = Simulation::kMinPeriodicRows;
  if (f.periodic() && f.ly < rows * d)
    return "--ly: periodic walls need at least " + std::to_string(rows) + " disk diameters (" + std::to_string(rows * d) + ")";
  if (lx < 3 * d) return "--n: too few disks for a box of height ly (L_x < 3 d)";
  return "";
}

std::string check_cell_size(const Flags& f) {
  if (f.cell_size != 0 && f.cell_size < diameter(f.eta))
    return "--cell-size: must be 0 (auto) or >= d = " + std::to_string(diameter(f.eta));
  const int rows = Simulation::kMinPeriodicRows;
  if (f.periodic() && f.cell_size > f.ly / rows)
    return "--cell-size: periodic walls need at least " + std::to_string(rows) + " cell rows (at most ly / " +
           std::to_string(rows) + " = " + std::to_string(f.ly / rows) + ")";
  return "";
}

// Strips and 2D bins of side dx: at least one bin across the box, and output arrays (every one the
// run keeps until it writes the file) that fit in memory.
std::string check_outputs(const Flags& f) {
  if (f.dx > f.ly) return "--dx: must be at most ly (" + std::to_string(f.ly) + ")";
  if (!whole_output_intervals(f.t_end, f.dt_out).empty()) return "";  // (that check's message)
  const OutputBytes bytes = output_bytes(gas_box(f.n, f.eta, f.ly, false), f.sampler_config(), f.n);
  if (bytes.total() <= kMaxOutputBytes) return "";
  char msg[300];
  std::snprintf(msg, sizeof msg, "--dt-out: the outputs would need %.3g GiB (profiles %.3g, 2D field %.3g, "
                "snapshots %.3g, diagnostics %.3g; at most %.3g): raise --dt-out or --dx",
                bytes.total() / kGiB, bytes.profiles / kGiB, bytes.field2d / kGiB, bytes.snapshots / kGiB,
                bytes.diagnostics / kGiB, kMaxOutputBytes / kGiB);
  return msg;
}

// The piston must leave room: the gas ahead of it stays below η = 0.8 on average.
std::string check_piston(const Flags& f) {
  const double lx = gas_box(f.n, f.eta, f.ly, false).lx;
  if (f.up * f.t_end >= lx * (1 - f.eta / 0.8))
    return "--up: the piston would compress the gas beyond eta = 0.8 by t-end (u_p t_end >= " +
           std::to_string(lx * (1 - f.eta / 0.8)) + " in a box of L_x = " + std::to_string(lx) + " from --n and --ly)";
  return "";
}

// The transport modes (setup/modes.hpp) are imposed on the gas at rest, elastic, with y periodic.
std::string check_mode(const Flags& f) {
  if (f.mode == "none") return "";
  if (f.up != 0 || f.eps != 1 || !f.periodic())
    return "--mode: a transport mode needs --up 0, --eps 1 and --walls periodic (the gas at rest and elastic)";
  if (f.mode == "thermal" && !(f.mode_amplitude < 1))
    return "--mode-amplitude: a thermal mode needs an amplitude below 1 (T (1 + a cos kx) > 0)";
  return "";
}

}  // namespace

void declare_flags(Cli& cli, Flags& f) {
  cli.integer("--n", f.n, "number of disks (the event queue's slots are 32-bit: at most 2^29)", {0.0, 536870912.0, true, false})
      .real("--eta", f.eta, "initial packing fraction eta1 (the set-up's random sequential addition jams near 0.547)",
            {0.0, kMaxSetupPacking, true, false})
      .real("--ly", f.ly, "box height in lambda1", positive())
      .real("--eps", f.eps, "restitution of inelastic collisions", restitution())
      .real("--ustar", f.ustar, "impact-speed threshold u* in u_rms1", non_negative())
      .real("--up", f.up, "piston speed in u_rms1 (0: piston at rest)", non_negative())
      .real("--t-therm", f.t_therm, "elastic thermalisation time before the piston starts", non_negative())
      .real("--t-end", f.t_end, "end time (piston started at t = 0)", positive())
      .real("--dt-out", f.dt_out, "output interval", positive())
      .real("--dx", f.dx, "strip width and 2D bin side, lambda1", positive())
      .times("--snapshots", f.snapshots, "times of the disk snapshots (later than t-end: skipped)")
      .word("--walls", f.walls, "top and bottom boundaries", {"reflective", "periodic"})
      .integer("--seed", f.seed, "random seed", non_negative())
      .output("--out", f.out, "output HDF5 file")
      .real("--tc", f.tc, "TC model: a collision within tc of a disk's previous one is elastic (0: off)", non_negative())
      .real("--cell-size", f.cell_size, "cell-grid side in lambda1, >= d (0: tuned to the density)", non_negative())
      .word("--timing", f.timing, "record wall-clock values (off: zeros, for byte-identical files)", {"on", "off"})
      .word("--progress", f.progress, "progress line on stderr every 5 s", {"on", "off"})
      .word("--mode", f.mode, "hydrodynamic mode imposed at t = 0 (transport measurements, SPEC section 10)",
            {"none", "shear", "thermal"})
      .real("--mode-amplitude", f.mode_amplitude, "amplitude: shear A (u_rms1), thermal a (of T)", non_negative());
  // (evaluated after parsing: they depend on several flags)
  cli.rule([&f] { return check_box(f); })
      .rule([&f] { return check_cell_size(f); })
      .rule([&f] { return check_outputs(f); })
      .rule([&f] { return whole_output_intervals(f.t_end, f.dt_out); })
      .rule([&f] { return check_piston(f); })
      .rule([&f] { return check_mode(f); });
}

}  // namespace granular::md
