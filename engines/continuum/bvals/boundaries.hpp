// Boundary conditions on the primitive fields: ghost cells filled before each step.
// * reflective: mirror image with the normal velocity reversed (a wall; the HLLC flux through it
//   carries no mass);
// * outflow: zero gradient (free boundary);
// * inflow: a prescribed state per ghost cell, given by a function of (x, y, t, cooled_to): its
//   position at the step's time t, its temperature cooled to cooled_to, as the interior's is when
//   the hydro step starts (Strang splitting: t + Δt/2 with cooling, else t);
// * periodic.
// x sides are filled first on the interior rows, then the y sides on every column, so corners are
// consistent.
#pragma once
#include <functional>

#include "grid.hpp"

namespace granular::euler {

enum class Bc { reflective, outflow, inflow, periodic };

struct PrimState {
  double rho, u, v, p;
};

struct Boundaries {
  Bc x_lo = Bc::reflective, x_hi = Bc::outflow, y_lo = Bc::reflective, y_hi = Bc::reflective;
  // State of an inflow ghost cell at centre (x, y) at time t, cooled to cooled_to (x_lo or x_hi
  // inflow only).
  std::function<PrimState(double x, double y, double t, double cooled_to)> inflow;

  void apply(const Grid& g, Fields& f, double t, double cooled_to) const;
};

}  // namespace granular::euler
