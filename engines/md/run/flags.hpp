// The flags of granular-md (SPEC section 7, plus --tc, --cell-size, --timing, --progress) and the
// checks across them, run before any work: box geometry, cell size, the memory the outputs need,
// whole output intervals, room for the piston.
#pragma once
#include <string>
#include <vector>

#include "cli.hpp"
#include "sampling/sampler.hpp"

namespace granular::md {

struct Flags {
  long n = 30000, seed = 1;
  double eta = 0.012, ly = 17.2, eps = 0.95, ustar = 10, up = 20, t_therm = 20, t_end = 6, dt_out = 0.05, dx = 0.5,
         tc = 0, cell_size = 0, mode_amplitude = 0.2;
  std::vector<double> snapshots{0.3, 1.5, 2.7, 3.9};
  std::string walls = "reflective", out = "run.h5", timing = "on", progress = "on", mode = "none";

  bool periodic() const { return walls == "periodic"; }
  // The snapshot times within the run (those after t_end are skipped).
  std::vector<double> snapshots_in_run() const;
  // The sampling of the run: strips, units, the number of output times and snapshots.
  SamplerConfig sampler_config() const;
};

// The outputs held in memory until written: at most this many bytes.
inline constexpr double kGiB = 1u << 30, kMaxOutputBytes = 4 * kGiB;

// Declares every flag of f on cli, with its range, and the checks across flags.
void declare_flags(Cli& cli, Flags& f);

}  // namespace granular::md
