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

struct Profiles {
  std::vector<double> time;
  std::vector<double> density, ux, uy, T, Txx, Tyy, p, pxx, c, density_rms;

  void sample(const Simulation& s, double t, const Units& units);
  // /profiles with its coordinates
  void write(H5Group& root, const Grid& grid, const Units& units) const;
};

// /snapshots/<index>: the full 2D fields at time t.
void write_snapshot(H5Group& snapshots, std::size_t index, double t, const Simulation& sim, const Units& units);

}  // namespace granular::euler
