// Boundary conditions (see boundaries.hpp).
#include "boundaries.hpp"

#include <stdexcept>

namespace granular::euler {

namespace {

// Fills ghost cell `ghost` from interior cell `src`, flipping velocity component `normal` for walls.
inline void copy_cell(Fields& f, int ghost, int src, int normal, bool flip) {
  for (int q = 0; q < 4; ++q) f.W[q][ghost] = f.W[q][src];
  if (flip) f.W[normal][ghost] = -f.W[normal][ghost];
}

void fill_x(const Grid& g, Fields& f, double t, double cooled_to, Bc bc, bool hi, const Boundaries& b) {
  for (int j = 0; j < g.ny; ++j) {
    for (int m = 1; m <= g.gx; ++m) {
      const int i_ghost = hi ? g.nx - 1 + m : -m;
      const int ghost = g.index(i_ghost, j);
      switch (bc) {
        case Bc::reflective: copy_cell(f, ghost, g.index(hi ? g.nx - m : m - 1, j), PU, true); break;
        case Bc::outflow: copy_cell(f, ghost, g.index(hi ? g.nx - 1 : 0, j), PU, false); break;
        case Bc::periodic: copy_cell(f, ghost, g.index(hi ? m - 1 : g.nx - m, j), PU, false); break;
        case Bc::inflow: {
          const PrimState s = b.inflow(g.xc(i_ghost), g.yc(j), t, cooled_to);
          f.W[PRHO][ghost] = s.rho;
          f.W[PU][ghost] = s.u;
          f.W[PV][ghost] = s.v;
          f.W[PP][ghost] = s.p;
          break;
        }
      }
    }
  }
}

void fill_y(const Grid& g, Fields& f, Bc bc, bool hi) {
  if (bc == Bc::inflow) throw std::logic_error("inflow boundaries along y are not supported");
  for (int m = 1; m <= g.gy; ++m) {
    const int j_ghost = hi ? g.ny - 1 + m : -m;
    const int j_src = bc == Bc::reflective ? (hi ? g.ny - m : m - 1)
                      : bc == Bc::outflow  ? (hi ? g.ny - 1 : 0)
                                           : (hi ? m - 1 : g.ny - m);
    for (int i = -g.gx; i < g.nx + g.gx; ++i)
      copy_cell(f, g.index(i, j_ghost), g.index(i, j_src), PV, bc == Bc::reflective);
  }
}

}  // namespace

void Boundaries::apply(const Grid& g, Fields& f, double t, double cooled_to) const {
  fill_x(g, f, t, cooled_to, x_lo, false, *this);
  fill_x(g, f, t, cooled_to, x_hi, true, *this);
  if (g.dim == 2) {
    fill_y(g, f, y_lo, false);
    fill_y(g, f, y_hi, true);
  }
}

}  // namespace granular::euler
