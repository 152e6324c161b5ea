// Uniform Cartesian grid with ghost cells, shared by the 1D and 2D runs (in 1D ny = 1 and there
// are no ghost rows), and the cell fields stored as structure of arrays, row-major (x fastest).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace granular::euler {

enum Var { RHO = 0, MX = 1, MY = 2, EN = 3 };     // conserved: ρ, ρu, ρv, E
enum Prim { PRHO = 0, PU = 1, PV = 2, PP = 3 };   // primitive: ρ, u, v, p

struct Grid {
  static constexpr int kGhosts = 2;  // ghost layers per side (two for MUSCL)
  int dim = 1;
  int nx = 1, ny = 1;       // interior cells
  int gx = kGhosts, gy = 0;  // ghost layers (none along y in 1D)
  double dx = 1, dy = 1;
  double x_lo = 0, y_lo = 0;

  static Grid make(int dim, int nx, int ny, double dx, double dy, double x_lo = 0, double y_lo = 0) {
    Grid g;
    g.dim = dim;
    g.nx = nx;
    g.ny = dim == 2 ? ny : 1;
    g.gy = dim == 2 ? kGhosts : 0;
    g.dx = dx;
    g.dy = dim == 2 ? dy : 1.0;
    g.x_lo = x_lo;
    g.y_lo = y_lo;
    return g;
  }
  int NX() const { return nx + 2 * gx; }
  int NY() const { return ny + 2 * gy; }
  int size() const { return NX() * NY(); }
  int index(int i, int j) const { return (j + gy) * NX() + (i + gx); }
  double xc(int i) const { return x_lo + (i + 0.5) * dx; }
  double yc(int j) const { return y_lo + (j + 0.5) * dy; }
  long cells() const { return static_cast<long>(nx) * ny; }
};

struct Fields {
  std::array<std::vector<double>, 4> U;        // conserved, time n
  std::array<std::vector<double>, 4> W;        // primitive of U (ghosts filled by the boundaries)
  std::array<std::vector<double>, 4> Wh;       // MUSCL-Hancock half-step cell-centre states
  std::array<std::vector<double>, 4> Sx, Sy;   // limited slopes (differences per cell)
  std::vector<std::uint8_t> shock_x, shock_y;  // cell in a strong shock along x, y (hybrid solver)
  // Memory per cell (ghosts included) of what allocate() makes: U, W, Wh, Sx, Sy and the two flags,
  // and the x and y face fluxes of a step (muscl_hancock.hpp, 4 doubles each).
  static constexpr double kBytesPerCell = 7 * 4 * sizeof(double) + 2 * sizeof(std::uint8_t);
  void allocate(const Grid& g) {
    for (auto* set : {&U, &W, &Wh, &Sx, &Sy})
      for (auto& v : *set) v.assign(g.size(), 0.0);
    shock_x.assign(g.size(), 0);
    shock_y.assign(g.size(), 0);
  }
};

}  // namespace granular::euler
