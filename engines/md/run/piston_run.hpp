// One run of granular-md (SPEC section 3): random disks; elastic thermalisation with the piston at
// rest from t = -t_therm to 0; at t = 0 the piston starts; sampling at every t_k = k Δt_out and the
// snapshot times, the cell size re-tuned to the density as the dense zone grows; then the HDF5 file
// of SPEC section 7 (temporary name, renamed when complete).
#pragma once
#include <chrono>
#include <vector>

#include "cli.hpp"
#include "run/flags.hpp"
#include "sampling/sampler.hpp"
#include "scheduler/simulation.hpp"

namespace granular::md {

class PistonRun {
 public:
  // Sets up the disks (an input error if random addition cannot place them: cli.fail).
  PistonRun(const Flags& flags, const Cli& cli);
  void run();
  void write(const Cli& cli) const;

 private:
  // What the run does at a time t_k or a snapshot time; at equal times the piston starts first
  // (t = 0: diagnostics count from there), then snapshot, sample.
  enum class Action { StartPiston = 0, Snapshot = 1, Reset = 2, Record = 3 };
  struct Step {
    double t;
    Action action;
    bool operator<(const Step& o) const { return t < o.t || (t == o.t && action < o.action); }
  };
  std::vector<Step> schedule() const;
  void record(double t);
  double wall() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count(); }

  const Flags& f_;
  std::chrono::steady_clock::time_point wall_start_;
  Box box_;
  bool auto_cells_;
  double max_cell_, cell_initial_;
  double setup_seconds_ = 0, sim_seconds_ = 0, sim_cpu_seconds_ = 0;
  long regrids_ = 0;
  Simulation sim_;
  Sampler sampler_;  // (allocated after the simulation's arrays, as they are used in the event loop)
};

}  // namespace granular::md
