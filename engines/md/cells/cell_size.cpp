// Cost model of the cell size (see cell_size.hpp).
#include "cells/cell_size.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cells/cell_grid.hpp"
#include "closures.hpp"

namespace granular::md {

namespace {
// Costs in ns on the benchmark machine, fitted (7 % rms) to `md-cell-size-scan` medians over cell
// sides 7.7-20 d at eta = 0.012 and 1.2-2.1 d at eta = 0.3, both scans at each: the
// fixed part of an event, one cell row copied for a scan, the cache misses of a large grid (per
// event, in proportion to the cells per disk), one pair checked with the single-precision pre-test
// and without it (the scan used depends on the side: kPrefilterCells), and a disk in a cell's
// overflow list (beyond the row's inline ids: a pointer chase and mispredicted loop exits).
constexpr double kEvent = 27.0, kRow = 13.0, kGrid = 32.0, kPairPrefiltered = 5.4, kPairDirect = 7.0, kOverflow = 50.0;

// E[max(N - k, 0)] for N ~ Poisson(mean): the disks of a cell beyond its k inline ids.
double mean_excess(double mean, int k) {
  double p = std::exp(-mean), below = 0.0;  // p = P(N = j)
  for (int j = 0; j < k; ++j) {
    below += (k - j) * p;
    p *= mean / (j + 1);
  }
  return mean - k + below;
}

double mean_abs_velocity(double u, double T) {  // E|v| for v ~ N(u, T) (m = 1)
  const double s = std::sqrt(std::max(T, 1e-12));
  return s * std::sqrt(2.0 / std::numbers::pi) * std::exp(-u * u / (2 * s * s)) + u * std::erf(u / (s * std::sqrt(2.0)));
}

// crossing_rate from the strip's mean speeds along x (drift included) and y, drift and diffusion
double crossings(double L, double h, double speed_x, double speed_y, double drift, double diffusion) {
  auto axis = [&](double speed, double u) { return std::max(u / L, speed / (L + h * L * speed / diffusion)); };
  return axis(speed_x, drift) + axis(speed_y, 0.0);
}
}  // namespace

double crossing_rate(double L, double h, double T, double nu, double ux) {
  return crossings(L, h, mean_abs_velocity(ux, T), mean_abs_velocity(0.0, T), std::abs(ux), T / nu);
}

CellCostModel::CellCostModel(double d, const std::vector<StripState>& strips) : d_(d) {
  // per strip, independent of the side: disks, density, collisions, mean speeds, drift, diffusion
  rates_.reserve(strips.size());
  for (const StripState& s : strips) {
    if (s.disks <= 0 || !(s.T > 0)) continue;
    const double eta = std::min(s.n * std::numbers::pi * d * d / 4, 0.85);
    const double nu = 2 * s.n * d * g2(eta) * std::sqrt(std::numbers::pi * s.T);
    rates_.push_back({s.disks, s.n, nu, mean_abs_velocity(s.ux, s.T), mean_abs_velocity(0.0, s.T), std::abs(s.ux), s.T / nu});
  }
}

double CellCostModel::cost(double L) const {
  const double pair = L >= kPrefilterCells * d_ ? kPairPrefiltered : kPairDirect;
  double cost = 0.0;
  for (const Rates& r : rates_) {
    const double per_cell = r.n * L * L, event = kEvent + kGrid / per_cell;
    // (the overflow term is below 1e-6 of the others under 0.3 disks a cell)
    const double excess = per_cell > 0.3 ? mean_excess(per_cell, CellGrid::kInline) : 0.0;
    const double cell = kRow + per_cell * pair + excess * kOverflow;  // one scanned
    cost += r.disks * (0.5 * r.nu * 2 * (event + 9 * cell) + crossings(L, hysteresis_band(L, d_), r.speed_x, r.speed_y, r.drift, r.diffusion) * (event + 3 * cell));
  }
  return cost;
}

double optimal_cell_size(double d, const std::vector<StripState>& strips, double max_size) {
  // The sides d·1.05^k up to max_size. The cost is unimodal in L on either side of the switch of
  // the scans (kPrefilterCells), so each of the two pieces is followed only until its cost rises
  // (the tests check the choice against every side): 2-6x fewer evaluations, which run at every
  // output time.
  const CellCostModel model(d, strips);
  double best = d, best_cost = HUGE_VAL, previous = HUGE_VAL;
  bool prefiltered = false, rising = false;
  for (double L = d; L <= max_size; L *= 1.05) {
    if ((L >= kPrefilterCells * d) != prefiltered) {  // the second piece begins
      prefiltered = true;
      rising = false;
      previous = HUGE_VAL;
    }
    if (rising) {
      if (prefiltered) break;
      continue;  // (on to the second piece)
    }
    const double cost = model.cost(L);
    rising = cost > previous;
    previous = cost;
    if (cost < best_cost) {
      best_cost = cost;
      best = L;
    }
  }
  return best;
}

double default_cell_size(double d, double n, double max_size) {
  return optimal_cell_size(d, {{1.0, n, kT1, 0.0}}, std::max(d, std::min(max_size, 100 * d)));
}

}  // namespace granular::md
