// One run of granular-md (see piston_run.hpp).
#include "run/piston_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "closures.hpp"
#include "h5file.hpp"
#include "setup/modes.hpp"
#include "setup/setup.hpp"
#include "support/cpu_time.hpp"

namespace granular::md {

namespace {
Disks place_disks(const Flags& f, const Box& box, const Cli& cli) {
  try {
    return random_disks(box, static_cast<std::size_t>(f.n), static_cast<std::uint64_t>(f.seed));
  } catch (const SetupJammed& e) {  // (an input error, found only by trying: nothing is written yet)
    cli.fail("--eta: " + std::string(e.what()) + " at eta = " + std::to_string(f.eta) + " with L_y = " +
             std::to_string(f.ly / box.d) + " d: lower --eta or widen --ly");
  }
}
}  // namespace

PistonRun::PistonRun(const Flags& f, const Cli& cli)
    : f_(f),
      wall_start_(std::chrono::steady_clock::now()),
      box_(gas_box(f.n, f.eta, f.ly, f.periodic())),
      // Cell size: tuned to the density (and re-tuned as the dense zone grows) unless given. (The flag
      // keeps its value, 0 for auto, in the provenance; the side used is cell_size_initial.)
      auto_cells_(f.cell_size == 0),
      max_cell_(box_.periodic ? f.ly / Simulation::kMinPeriodicRows : f.ly),
      cell_initial_(auto_cells_ ? default_cell_size(box_.d, number_density(f.eta), max_cell_) : f.cell_size),
      sim_(box_, CollisionRule{f.eps, f.ustar, f.tc, true}, f.up, cell_initial_, place_disks(f, box_, cli), -f.t_therm),
      sampler_(box_, f.sampler_config(), static_cast<std::size_t>(f.n)) {
  setup_seconds_ = wall();
  sim_.progress = f.progress == "on";
  sim_.tally = &sampler_.tally();
}

std::vector<PistonRun::Step> PistonRun::schedule() const {
  std::vector<Step> steps;
  const long k_first = -static_cast<long>(std::floor(f_.t_therm / f_.dt_out + 1e-9));
  const long k_last = output_intervals(f_.t_end, f_.dt_out);
  for (long k = k_first; k <= k_last; ++k) steps.push_back({k * f_.dt_out, k < 0 ? Action::Reset : Action::Record});
  steps.push_back({0.0, Action::StartPiston});
  for (const double ts : f_.snapshots_in_run()) steps.push_back({ts, Action::Snapshot});
  std::stable_sort(steps.begin(), steps.end());
  return steps;
}

void PistonRun::run() {
  const std::vector<Step> steps = schedule();
  sampler_.reset(-f_.t_therm);
  const double sim_start = wall(), cpu_start = process_cpu_seconds();
  for (const Step& s : steps) {
    sim_.advance_to(s.t);
    switch (s.action) {
      case Action::Reset: sampler_.reset(s.t); break;
      case Action::Record: record(s.t); break;
      case Action::Snapshot: sampler_.snapshot(sim_, s.t); break;
      case Action::StartPiston:
        impose_mode(sim_, mode_from_name(f_.mode), f_.mode_amplitude);
        sim_.start_piston();
        sampler_.set_origin(sim_);
        break;
    }
  }
  sim_seconds_ = wall() - sim_start;
  sim_cpu_seconds_ = process_cpu_seconds() - cpu_start;
  if (sim_.progress)
    std::fprintf(stderr, "granular-md: done: %llu events, %llu collisions in %.2f s (%.3g collisions/s)\n",
                 static_cast<unsigned long long>(sim_.counters.events),
                 static_cast<unsigned long long>(sim_.counters.collisions), sim_seconds_,
                 sim_.counters.collisions / sim_seconds_);
}

void PistonRun::record(double t) {
  sampler_.record(sim_, t, f_.timing == "on" ? wall() : 0.0);
  if (!auto_cells_) return;
  const double best = optimal_cell_size(box_.d, sampler_.strip_states(), max_cell_);
  if (std::abs(best / sim_.cell_size() - 1) > 0.25) {
    sim_.regrid(best);
    ++regrids_;
  }
}

void PistonRun::write(const Cli& cli) const {
  const bool timed = f_.timing == "on";
  const double n1 = number_density(f_.eta);
  std::vector<double> written = f_.snapshots_in_run();  // in time order, as the groups /snapshots/0, 1, ...
  std::sort(written.begin(), written.end());
  H5File file(f_.out);
  file.provenance("granular-md", cli.parameters());
  H5Group& root = file.root();
  const Counters& c = sim_.counters;
  root.attributes({{"d", box_.d},
                   {"lx", box_.lx},
                   {"mode_wavenumber", mode_wavenumber(box_.lx)},
                   {"n1", n1},
                   {"p1", n1 * kT1 * z_henderson(f_.eta)},
                   {"cell_size_initial", cell_initial_},
                   {"cell_size_final", sim_.cell_size()},
                   {"regrids", static_cast<std::int64_t>(regrids_)},
                   {"cells_x", static_cast<std::int64_t>(sim_.cells().nx)},
                   {"cells_y", static_cast<std::int64_t>(sim_.cells().ny)},
                   {"snapshots_written", written},
                   {"n_events", static_cast<std::int64_t>(c.events)},
                   {"n_collisions", static_cast<std::int64_t>(c.collisions)},
                   {"n_inelastic_collisions", static_cast<std::int64_t>(c.inelastic)},
                   {"n_cell_crossings", static_cast<std::int64_t>(c.cell_crossings)},
                   {"n_wall_hits", static_cast<std::int64_t>(c.wall_hits)},
                   {"n_piston_hits", static_cast<std::int64_t>(c.piston_hits)},
                   {"n_stale_events", static_cast<std::int64_t>(c.stale)},
                   {"max_overlap", sim_.max_overlap()},
                   {"setup_seconds", timed ? setup_seconds_ : 0.0},
                   {"simulation_seconds", timed ? sim_seconds_ : 0.0},
                   {"simulation_cpu_seconds", timed ? sim_cpu_seconds_ : 0.0},
                   {"collisions_per_cpu_second", timed ? c.collisions / sim_cpu_seconds_ : 0.0},
                   {"events_per_second", timed ? c.events / sim_seconds_ : 0.0},
                   {"collisions_per_second", timed ? c.collisions / sim_seconds_ : 0.0},
                   {"counts_note", std::string("run statistics cover thermalisation and the piston phase; "
                                               "rates are per second of simulation_seconds (wall clock of the event loop and sampling)")}});
  sampler_.write(root);
  root.attribute("wall_seconds", timed ? wall() : 0.0);
  file.commit();
}

}  // namespace granular::md
