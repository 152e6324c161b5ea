// Choice of the cell-grid side for the MD engine from a cost model of the event loop: per unit time,
// each collision costs two full predictions (9 cells of n L² disks each) and each cell crossing one
// partial prediction (3 new cells), every event a fixed overhead and one growing with the number of
// cells per disk (a large grid misses the cache), every cell scanned a row copy, every pair a check
// whose cost depends on the scan (pre-tested or direct, by the side). With the collision rate of Enskog
// (ν = 2 n d g2 √(πT)) and the crossing rate of a drifting Maxwellian through cells with hysteresis
// (crossing_rate), the side L >= d minimising the summed cost over the strips is returned. The piston run re-chooses it as the
// dense zone at the piston grows (the optimum moves from ≈ 0.3 λ1 to ≈ 0.07 λ1 there).
#pragma once
#include <vector>

namespace granular::md {

// Cells of at least this many diameters are scanned with the single-precision pre-test of the pairs
// (few pairs meet), smaller ones directly in double precision (measured: the two break even near 3 d).
inline constexpr double kPrefilterCells = 3.0;

// Hysteresis of the cell crossings: a disk leaves its cell only a distance h past the edge, so that
// one turned back by a collision just after crossing need not cross again. Disks two cells apart
// are then L - 2h apart, at least d for h <= (L - d) / 2; the engine uses kCellHysteresis of that
// (the 2 % keep them more than d apart despite round-off).
inline constexpr double kCellHysteresis = 0.98;
inline double hysteresis_band(double L, double d, double fraction = kCellHysteresis) { return fraction * 0.5 * (L - d); }

// Cell crossings per disk and unit time, both axes, through cells of side L with hysteresis band h,
// in a gas of temperature T, collision rate nu and mean x velocity ux. Without hysteresis the
// Maxwellian flux (E|v_x| + E|v_y|) / L. With it, per axis, the time between crossings is that of
// free flight across the cell, L / E|v|, plus that of a random walk (D = T / nu) leaving an
// interval 2h behind it and L ahead, 2h L / 2D; a drift crosses at |ux| / L at least. (The cost
// model takes the full band; a periodic channel of 5 rows has a smaller one in y.)
double crossing_rate(double L, double h, double T, double nu, double ux);
struct StripState {
  double disks;  // number of disks in the strip
  double n;      // number density
  double T;      // temperature (code units, T1 = 1/2)
  double ux;     // mean x velocity in the lab frame (cells are fixed in the lab frame)
};

// The model's cost per unit time of the event loop with cells of side L (ns on the benchmark
// machine), for the given strips and disk diameter d.
class CellCostModel {
 public:
  CellCostModel(double d, const std::vector<StripState>& strips);
  double cost(double L) const;

 private:
  struct Rates {
    // per strip: disks, density, collision rate, E|v_x| (drift included), E|v_y|, |u_x|, D = T / nu
    double disks, n, nu, speed_x, speed_y, drift, diffusion;
  };
  double d_;
  std::vector<Rates> rates_;
};

// Smallest-cost side among d·1.05^k in [d, max_size].
double optimal_cell_size(double d, const std::vector<StripState>& strips, double max_size);

// The uniform gas at rest: n, T = T1.
double default_cell_size(double d, double n, double max_size = 1e300);

}  // namespace granular::md
