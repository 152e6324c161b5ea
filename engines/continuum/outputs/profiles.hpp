// The profile series of granular-continuum (SPEC section 7): per output time and cell column, ρ, u_x,
// u_y, T, T_xx, T_yy, p, p_xx, c and (2D) the transverse density RMS. In 2D they are strip averages
// as the MD engine's are over its disks: velocities mass-weighted, and temperatures and pressures
// moments about that mean velocity, so that velocity differences across y count as the disks'
// would (T_xx = <ρT>/<ρ> + <ρ(u - ū)²>/<ρ>, P_xx = <p> + <ρ(u - ū)²>; T, p the half traces).
#pragma once
#include <vector>

#include "h5file.hpp"
#include "problems/problem.hpp"
#include "simulation.hpp"

namespace granular::euler {

// The seed diagnostic of SPEC section 9 (2D): per output time the front x_s (the cell column nearest
// the inflow whose mean u_x is above half the inflow's, i.e. the gas has been slowed by the shock;
// 0 before there is one) and the RMS of the incoming gas just ahead of it, the x-mean of
// density_rms² over kAheadGap <= x - x_s < kAheadGap + kAheadWidth (at least kAheadCells cells each),
// square-rooted. The seeded RMS is the same over the whole grid at t = 0: the field the inflow feeds.
inline constexpr double kAheadGap = 1.0, kAheadWidth = 2.0;  // λ1
inline constexpr int kAheadCells = 2;

struct Profiles {
  std::vector<double> time;
  std::vector<double> density, ux, uy, T, Txx, Tyy, p, pxx, c, density_rms;
  std::vector<double> front, incoming_rms;  // 2D: per output time
  double seeded_rms = 0.0;                  // 2D: of the t = 0 sample

  void sample(const Simulation& s, double t, const Units& units);
  // /profiles with its coordinates
  void write(H5Group& root, const Grid& grid, const Units& units) const;
};

// /snapshots/<index>: the full 2D fields at time t.
void write_snapshot(H5Group& snapshots, std::size_t index, double t, const Simulation& sim, const Units& units);

}  // namespace granular::euler
