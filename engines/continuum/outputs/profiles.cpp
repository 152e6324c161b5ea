// Profiles and snapshots of granular-continuum (see profiles.hpp).
#include "outputs/profiles.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace granular::euler {

void Profiles::sample(const Simulation& s, double t, const Units& units) {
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
    density.push_back(mean / units.rho);
    ux.push_back(u_mean);
    uy.push_back(v_mean);
    Txx.push_back((mT + sxx) / m / units.T);
    Tyy.push_back((mT + syy) / m / units.T);
    T.push_back((mT + 0.5 * (sxx + syy)) / m / units.T);
    pxx.push_back((sp + sxx) / g.ny / units.p);
    p.push_back((sp + 0.5 * (sxx + syy)) / g.ny / units.p);
    c.push_back(sc / g.ny);
    density_rms.push_back(std::sqrt(var / g.ny));
  }
  if (g.dim != 2) return;
  const std::size_t row = density.size() - g.nx;  // this sample's first column
  int i_s = -1;
  for (int i = g.nx - 1; i >= 0 && i_s < 0; --i)
    if (ux[row + i] > 0.5 * ux[row + g.nx - 1]) i_s = i;
  const double x_s = i_s < 0 ? 0.0 : g.xc(i_s);
  const double gap = std::max(kAheadGap, kAheadCells * g.dx), width = std::max(kAheadWidth, kAheadCells * g.dx);
  double sum = 0.0, all = 0.0;
  int n = 0;
  for (int i = 0; i < g.nx; ++i) {
    const double r = density_rms[row + i], d = g.xc(i) - x_s;
    all += r * r;
    if (d >= gap && d < gap + width) {
      sum += r * r;
      ++n;
    }
  }
  front.push_back(x_s);
  incoming_rms.push_back(n > 0 ? std::sqrt(sum / n) : std::nan(""));
  if (time.size() == 1) seeded_rms = std::sqrt(all / g.nx);
}

void Profiles::write(H5Group& root, const Grid& grid, const Units& units) const {
  H5Group g = root.group("profiles");
  std::vector<double> xs(grid.nx);
  for (int i = 0; i < grid.nx; ++i) xs[i] = grid.xc(i);
  g.coordinate("time", time, units.of("lambda1/u_rms1"), "time since the piston started");
  g.coordinate("x", xs, units.of("lambda1"), "cell centre, distance from the piston face");
  const std::vector<std::string> tx{"time", "x"};
  g.variable("density", tx, density, units.of("rho1"), "density (y-averaged in 2D)");
  g.variable("ux", tx, ux, units.of("u_rms1"), "velocity along x, piston frame (mass-weighted)");
  g.variable("uy", tx, uy, units.of("u_rms1"), "velocity along y (mass-weighted)");
  g.variable("T", tx, T, units.of("T1"), "granular temperature (2D: about the strip's mean velocity)");
  g.variable("Txx", tx, Txx, units.of("T1"), "T + velocity variance along x across y (1D: T)");
  g.variable("Tyy", tx, Tyy, units.of("T1"), "T + velocity variance along y across y (1D: T)");
  g.variable("p", tx, p, units.of("p1"), "pressure from the EOS (2D: + the half trace of the Reynolds stress across y)");
  g.variable("pxx", tx, pxx, units.of("p1"), "p_xx (EOS + Reynolds stress across y; 1D: p)");
  g.variable("c", tx, c, units.of("u_rms1"), "EOS sound speed c^2 = T[Z + eta Z' + Z^2]");
  if (grid.dim != 2) return;
  g.variable("density_rms", tx, density_rms, "1", "RMS over y of rho/mean_y(rho) - 1");
  g.variable("front", {"time"}, front, units.of("lambda1"),
             "front: the column nearest the inflow with mean u_x above half the inflow's (0: none)");
  g.variable("incoming_rms", {"time"}, incoming_rms, "1",
             "RMS of rho/mean_y(rho) - 1 of the incoming gas 1-3 lambda1 ahead of the front (x-mean of squares)");
}

void write_snapshot(H5Group& snapshots, std::size_t index, double t, const Simulation& sim, const Units& units) {
  const Grid& grid = sim.grid();
  H5Group s = snapshots.group(std::to_string(index));
  s.attribute("time", t);
  std::vector<double> xs(grid.nx), ys(grid.ny), rho(grid.cells()), T(grid.cells()), u(grid.cells()), v(grid.cells());
  for (int i = 0; i < grid.nx; ++i) xs[i] = grid.xc(i);
  for (int j = 0; j < grid.ny; ++j) ys[j] = grid.yc(j);
  for (int i = 0; i < grid.nx; ++i)
    for (int j = 0; j < grid.ny; ++j) {
      const std::size_t k = static_cast<std::size_t>(i) * grid.ny + j;
      const PrimState w = sim.primitive(i, j);
      rho[k] = w.rho / units.rho;
      T[k] = sim.temperature(i, j) / units.T;
      u[k] = w.u;
      v[k] = w.v;
    }
  s.coordinate("x", xs, units.of("lambda1"), "distance from the piston face");
  s.coordinate("y", ys, units.of("lambda1"), "transverse position");
  s.variable("density", {"x", "y"}, rho, units.of("rho1"), "density");
  s.variable("T", {"x", "y"}, T, units.of("T1"), "granular temperature");
  s.variable("ux", {"x", "y"}, u, units.of("u_rms1"), "velocity along x, piston frame");
  s.variable("uy", {"x", "y"}, v, units.of("u_rms1"), "velocity along y");
}

}  // namespace granular::euler
