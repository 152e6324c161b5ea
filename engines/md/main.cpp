// granular-md: event-driven MD of a piston-driven shock in a 2D granular gas of hard disks with
// the viscoelastic impact-speed threshold of Sirmas & Radulescu (SPEC sections 1, 3, 7).
//
// Steps: (1) parse and validate flags; (2) derive d, n1 and L_x from N, η1, L_y (units of SPEC 1);
// (3) random disks; (4) thermalise elastically with the piston at rest from t = -t_therm to 0;
// (5) at t = 0 start the piston; (6) sample at every t_k = k Δt_out and the snapshot times;
// (7) write the HDF5 file (temporary name, renamed when complete).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli.hpp"
#include "closures.hpp"
#include "cpu_time.hpp"
#include "h5file.hpp"
#include "sampler.hpp"
#include "setup.hpp"
#include "simulation.hpp"

using namespace granular;
using namespace granular::md;

namespace {
constexpr double kGiB = 1u << 30, kMaxOutputBytes = 4 * kGiB;  // the outputs held in memory until written
// At equal times: the piston starts first (t = 0: diagnostics count from there), then snapshot, sample.
enum class Action { StartPiston = 0, Snapshot = 1, Reset = 2, Record = 3 };
struct Step {
  double t;
  Action action;
  bool operator<(const Step& o) const { return t < o.t || (t == o.t && action < o.action); }
};
}  // namespace

int main(int argc, char** argv) {
  const auto wall_start = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };
  auto cpu = process_cpu_seconds;

  // (1) flags of SPEC section 7, plus --tc, --cell-size, --timing, --progress.
  long n = 30000, seed = 1;
  double eta = 0.012, ly = 17.2, eps = 0.95, ustar = 10, up = 20, t_therm = 20, t_end = 6, dt_out = 0.05,
         dx = 0.5, tc = 0, cell_size = 0;
  std::vector<double> snapshots{0.3, 1.5, 2.7, 3.9};
  std::string walls = "reflective", out = "run.h5", timing = "on", progress = "on";
  Cli cli("granular-md", "Event-driven MD of a piston-driven shock in a viscoelastic granular gas (2D hard disks)");
  cli.integer("--n", n, "number of disks (the event queue's slots are 32-bit: at most 2^29)", {0.0, 536870912.0, true, false})
      .real("--eta", eta, "initial packing fraction eta1 (the set-up's random sequential addition jams near 0.547)",
            {0.0, kMaxSetupPacking, true, false})
      .real("--ly", ly, "box height in lambda1", positive())
      .real("--eps", eps, "restitution of inelastic collisions", restitution())
      .real("--ustar", ustar, "impact-speed threshold u* in u_rms1", non_negative())
      .real("--up", up, "piston speed in u_rms1 (0: piston at rest)", non_negative())
      .real("--t-therm", t_therm, "elastic thermalisation time before the piston starts", non_negative())
      .real("--t-end", t_end, "end time (piston started at t = 0)", positive())
      .real("--dt-out", dt_out, "output interval", positive())
      .real("--dx", dx, "strip width and 2D bin side, lambda1", positive())
      .times("--snapshots", snapshots, "times of the disk snapshots (later than t-end: skipped)")
      .word("--walls", walls, "top and bottom boundaries", {"reflective", "periodic"})
      .integer("--seed", seed, "random seed", non_negative())
      .output("--out", out, "output HDF5 file")
      .real("--tc", tc, "TC model: a collision within tc of a disk's previous one is elastic (0: off)",
            non_negative())
      .real("--cell-size", cell_size, "cell-grid side in lambda1, >= d (0: tuned to the density)", non_negative())
      .word("--timing", timing, "record wall-clock values (off: zeros, for byte-identical files)", {"on", "off"})
      .word("--progress", progress, "progress line on stderr every 5 s", {"on", "off"});
  // (2) geometry in the units of SPEC section 1.
  // (evaluated after parsing: they depend on --eta, --n, --ly)
  auto lx = [&] { return gas_box(n, eta, ly, false).lx; };
  auto snapshots_in_run = [&] {
    return static_cast<std::size_t>(std::count_if(snapshots.begin(), snapshots.end(), [&](double ts) { return ts <= t_end + 1e-12; }));
  };
  auto sampler_config = [&] {
    const double n1 = number_density(eta);
    return SamplerConfig{dx, n1, n1 * kT1 * z_henderson(eta), up, static_cast<std::size_t>(output_intervals(t_end, dt_out)) + 1,
                         snapshots_in_run()};
  };
  cli.rule([&]() -> std::string {
        const double d = diameter(eta);
        if (ly < 3 * d) return "--ly: must be at least 3 disk diameters (" + std::to_string(3 * d) + ")";
        const int rows = Simulation::kMinPeriodicRows;
        if (walls == "periodic" && ly < rows * d)
          return "--ly: periodic walls need at least " + std::to_string(rows) + " disk diameters (" +
                 std::to_string(rows * d) + ")";
        if (lx() < 3 * d) return "--n: too few disks for a box of height ly (L_x < 3 d)";
        return "";
      })
      .rule([&]() -> std::string {
        if (cell_size != 0 && cell_size < diameter(eta))
          return "--cell-size: must be 0 (auto) or >= d = " + std::to_string(diameter(eta));
        const int rows = Simulation::kMinPeriodicRows;
        if (walls == "periodic" && cell_size > ly / rows)
          return "--cell-size: periodic walls need at least " + std::to_string(rows) + " cell rows (at most ly / " +
                 std::to_string(rows) + " = " + std::to_string(ly / rows) + ")";
        return "";
      })
      .rule([&]() -> std::string {
        // Strips and 2D bins of side dx: at least one bin across the box, and output arrays that fit
        // in memory.
        if (dx > ly) return "--dx: must be at most ly (" + std::to_string(ly) + ")";
        if (!whole_output_intervals(t_end, dt_out).empty()) return "";  // (that rule's message)
        const OutputBytes bytes = output_bytes(gas_box(n, eta, ly, false), sampler_config(), n);
        if (bytes.total() > kMaxOutputBytes) {
          char msg[300];
          std::snprintf(msg, sizeof msg, "--dt-out: the outputs would need %.3g GiB (profiles %.3g, 2D field %.3g, "
                        "snapshots %.3g, diagnostics %.3g; at most %.3g): raise --dt-out or --dx",
                        bytes.total() / kGiB, bytes.profiles / kGiB, bytes.field2d / kGiB, bytes.snapshots / kGiB,
                        bytes.diagnostics / kGiB, kMaxOutputBytes / kGiB);
          return msg;
        }
        return "";
      })
      .rule([&] { return whole_output_intervals(t_end, dt_out); })
      .rule([&]() -> std::string {
        // The piston must leave room: the gas ahead of it stays below η = 0.8 on average.
        if (up * t_end >= lx() * (1 - eta / 0.8))
          return "--up: the piston would compress the gas beyond eta = 0.8 by t-end (u_p t_end >= " +
                 std::to_string(lx() * (1 - eta / 0.8)) + " in a box of L_x = " + std::to_string(lx()) +
                 " from --n and --ly)";
        return "";
      });
  cli.parse(argc, argv);
  const double d = diameter(eta), n1 = number_density(eta);
  const bool timed = timing == "on";

  try {
    const Box box = gas_box(n, eta, ly, walls == "periodic");
    // Cell size: tuned to the density (and re-tuned as the dense zone grows) unless given.
    const bool auto_cells = cell_size == 0;
    const double max_cell = box.periodic ? ly / Simulation::kMinPeriodicRows : ly;
    // (the flag keeps its value, 0 for auto, in the provenance; the side used is cell_size_initial)
    const double cell_initial = auto_cells ? default_cell_size(d, n1, max_cell) : cell_size;
    long regrids = 0;
    const double p1 = n1 * kT1 * z_henderson(eta);

    // (3) random disks, (4) thermalisation from t = -t_therm, elastic, piston at rest.
    Disks disks;
    try {
      disks = random_disks(box, static_cast<std::size_t>(n), static_cast<std::uint64_t>(seed));
    } catch (const SetupJammed& e) {  // (an input error, found only by trying: nothing is written yet)
      cli.fail("--eta: " + std::string(e.what()) + " at eta = " + std::to_string(eta) + " with L_y = " +
               std::to_string(ly / d) + " d: lower --eta or widen --ly");
    }
    CollisionRule rule{eps, ustar, tc, true};
    const double setup_seconds = wall();
    Simulation sim(box, rule, up, cell_initial, std::move(disks), -t_therm);
    sim.progress = progress == "on";
    Sampler sampler(box, sampler_config(), static_cast<std::size_t>(n));
    sim.tally = &sampler.tally();

    // (5), (6) the schedule of sampling actions.
    std::vector<Step> steps;
    const long k_first = -static_cast<long>(std::floor(t_therm / dt_out + 1e-9));
    const long k_last = output_intervals(t_end, dt_out);
    for (long k = k_first; k <= k_last; ++k) steps.push_back({k * dt_out, k < 0 ? Action::Reset : Action::Record});
    steps.push_back({0.0, Action::StartPiston});
    std::vector<double> written;  // in time order, as the groups /snapshots/0, 1, ...
    for (double ts : snapshots)
      if (ts <= t_end + 1e-12) {
        steps.push_back({ts, Action::Snapshot});
        written.push_back(ts);
      }
    std::sort(written.begin(), written.end());
    std::stable_sort(steps.begin(), steps.end());
    sampler.reset(-t_therm);

    const double sim_start = wall(), cpu_start = cpu();
    for (const Step& s : steps) {
      sim.advance_to(s.t);
      switch (s.action) {
        case Action::Reset: sampler.reset(s.t); break;
        case Action::Record: {
          sampler.record(sim, s.t, timed ? wall() : 0.0);
          if (auto_cells) {
            const double best = optimal_cell_size(d, sampler.strip_states(), max_cell);
            if (std::abs(best / sim.cell_size() - 1) > 0.25) {
              sim.regrid(best);
              ++regrids;
            }
          }
          break;
        }
        case Action::Snapshot: sampler.snapshot(sim, s.t); break;
        case Action::StartPiston:
          sim.start_piston();
          sampler.set_origin(sim);
          break;
      }
    }
    const double sim_seconds = wall() - sim_start, sim_cpu_seconds = cpu() - cpu_start;

    // (7) output.
    H5File file(out);
    file.provenance("granular-md", cli.parameters());
    H5Group& root = file.root();
    const Counters& c = sim.counters;
    root.attributes({{"d", d},
                     {"lx", box.lx},
                     {"n1", n1},
                     {"p1", p1},
                     {"cell_size_initial", cell_initial},
                     {"cell_size_final", sim.cell_size()},
                     {"regrids", static_cast<std::int64_t>(regrids)},
                     {"cells_x", static_cast<std::int64_t>(sim.cells().nx)},
                     {"cells_y", static_cast<std::int64_t>(sim.cells().ny)},
                     {"snapshots_written", written},
                     {"n_events", static_cast<std::int64_t>(c.events)},
                     {"n_collisions", static_cast<std::int64_t>(c.collisions)},
                     {"n_inelastic_collisions", static_cast<std::int64_t>(c.inelastic)},
                     {"n_cell_crossings", static_cast<std::int64_t>(c.cell_crossings)},
                     {"n_wall_hits", static_cast<std::int64_t>(c.wall_hits)},
                     {"n_piston_hits", static_cast<std::int64_t>(c.piston_hits)},
                     {"n_stale_events", static_cast<std::int64_t>(c.stale)},
                     {"max_overlap", sim.max_overlap()},
                     {"setup_seconds", timed ? setup_seconds : 0.0},
                     {"simulation_seconds", timed ? sim_seconds : 0.0},
                     {"simulation_cpu_seconds", timed ? sim_cpu_seconds : 0.0},
                     {"collisions_per_cpu_second", timed ? c.collisions / sim_cpu_seconds : 0.0},
                     {"events_per_second", timed ? c.events / sim_seconds : 0.0},
                     {"collisions_per_second", timed ? c.collisions / sim_seconds : 0.0},
                     {"counts_note", std::string("run statistics cover thermalisation and the piston phase; "
                                                 "rates are per second of simulation_seconds (wall clock of the event loop and sampling)")}});
    sampler.write(root);
    root.attribute("wall_seconds", timed ? wall() : 0.0);
    file.commit();
    if (sim.progress)
      std::fprintf(stderr, "granular-md: done: %llu events, %llu collisions in %.2f s (%.3g collisions/s)\n",
                   static_cast<unsigned long long>(c.events), static_cast<unsigned long long>(c.collisions),
                   sim_seconds, c.collisions / sim_seconds);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "granular-md: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
