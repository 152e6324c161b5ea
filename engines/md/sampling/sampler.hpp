// Sampling of SPEC section 3 at every output time t_k = k Δt_out: strip moments in the piston
// frame, derived fields, measured (kinetic + collisional virial) pressure, per-strip collision
// counts, the 2D density field, disk snapshots and the global diagnostics; written to the HDF5
// layout of SPEC section 7.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "cells/cell_size.hpp"
#include "h5file.hpp"
#include "scheduler/simulation.hpp"

namespace granular::md {

struct SamplerConfig {
  double dx = 0.5;   // strip width and 2D bin side (λ1)
  double n1 = 1.0;   // initial number density (λ1^-2): density unit
  double p1 = 1.0;   // n1 T1 Z_H(η1): pressure unit
  double up = 0.0;   // piston speed: profile velocities are in the piston frame (v_x - u_p)
  std::size_t records = 0;    // output times t_k >= 0 (the arrays are sized for them up front)
  std::size_t snapshots = 0;  // disk snapshots
};

// The bytes of every output array a run keeps in memory until it writes the file (profiles, the 2D
// field, snapshots, diagnostics), for a box with n disks: what the engine refuses above its limit.
struct OutputBytes {
  double profiles = 0, field2d = 0, snapshots = 0, diagnostics = 0;
  double total() const { return profiles + field2d + snapshots + diagnostics; }
};
OutputBytes output_bytes(const Box& box, const SamplerConfig& config, std::size_t n);

class Sampler {
 public:
  // For n disks; reserves the arrays of config.records output times and config.snapshots snapshots.
  Sampler(const Box& box, const SamplerConfig& config, std::size_t n);

  StripTally& tally() { return tally_; }
  // Starts a new collisional-sum interval at time t (discarding the current one).
  void reset(double t);
  // Records the output time t: profiles (with the collisional sums since the last reset/record),
  // 2D field and diagnostics; then starts the next interval.
  void record(const Simulation& sim, double t, double wall_seconds);
  // The strips at the last record (lab-frame velocity), for the choice of the cell size.
  const std::vector<StripState>& strip_states() const { return states_; }
  void snapshot(const Simulation& sim, double t);
  // Counters at t = 0, so that the diagnostics count from the start of the piston.
  void set_origin(const Simulation& sim);

  void write(H5Group& root) const;
  std::size_t strips() const { return ns_; }

 private:
  struct Moments {  // of one strip (one record per strip: one address per disk)
    double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  };
  // The strips' series at t from their moments (piston at xp) and the collisional sums; the
  // global diagnostics.
  void record_strips(const std::vector<Moments>& moments, double xp, double t);
  void record_diagnostics(const Simulation& sim, double t, double wall_seconds);

  Box box_;
  SamplerConfig c_;
  std::size_t n_, ns_, ny2_;
  StripTally tally_;
  double interval_start_ = 0.0;
  Counters origin_{};
  double origin_work_ = 0.0, origin_dissipated_ = 0.0;

  std::vector<StripState> states_;
  std::vector<double> times_;
  std::vector<std::int32_t> count_, collisions_, inelastic_;
  // The 2D field as the bin of every disk at every output time (n_ per record): the sampling costs
  // O(n) whatever the number of bins, which in a dense gas on fine bins far exceeds n (mostly empty).
  std::vector<std::int32_t> field_bins_;
  std::vector<std::int32_t> field2d() const;  // counts per bin: time x strip x row
  std::vector<double> sum_vx_, sum_vy_, sum_vxx_, sum_vyy_, sum_vxy_, virial_xx_, virial_yy_, dissipation_;
  std::vector<double> density_, ux_, uy_, T_, Txx_, Tyy_, p_, pxx_;
  struct Diag {
    std::vector<double> time, kinetic_energy, piston_work, dissipated, collisions, inelastic_collisions, events,
        cell_crossings, wall_hits, piston_hits, stale_events, wall_seconds, cell_size;
  } diag_;
  struct Snapshot {
    double time;
    std::vector<double> x, y, vx, vy;
  };
  std::vector<Snapshot> snapshots_;
};

}  // namespace granular::md
